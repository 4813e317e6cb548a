// ahcc_ros_node: the AHCC ball detector as a C++ ROS 1 node. The same topics, parameters, track
// output, malformed-message handling, counters and shutdown as the Python node (`ahcc ros`,
// python/ahcc_native/stream/ros.py, whose docstring is the specification); the detector is a plan
// (plan.hpp) that `ahcc ros --native` writes from the Python Detector before it starts this program.
//
// Threads: roscpp's spinner thread runs the subscriber callback, which only keeps the message as the
// latest one; one worker thread decodes, detects, tracks and publishes it. A message replaced before
// the worker takes it is dropped and counted (dropped_stale), and the tracker is told how many
// camera frames passed. SIGINT and SIGTERM end the node with status 0 and one JSON line of counters.
#include <geometry_msgs/PointStamped.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "ahcc/stream/latency.hpp"
#include "ahcc/stream/plan.hpp"
#include "ahcc/stream/tracker.hpp"

namespace {

using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) { g_stop.store(true); }

/// A node parameter: its name, its type (s: string, b: bool, i: int, f: float) and default.
struct Param {
    const char* name;
    char type;
    const char* fallback;
    const char* help;
};

const std::vector<Param> kParams = {
    {"plan", 's', "", "the detector's plan file (ahcc ros --native writes it from a model)"},
    {"image_topic", 's', "/camera/image_raw", "sensor_msgs/Image topic to subscribe to"},
    {"ball_topic", 's', "/ahcc/ball", "geometry_msgs/PointStamped topic to publish (x, y, z = centre, radius)"},
    {"annotated_topic", 's', "", "publish annotated frames on this sensor_msgs/Image topic (empty: off)"},
    {"publish_coasting", 'b', "true", "also publish the predicted position while the track coasts"},
    {"max_coast", 'i', "5", "frames a track survives without a detection"},
    {"gate", 'f', "9.21", "Mahalanobis gate (chi-square, 2 dof)"},
    {"max_distance", 'f', "0.0", "pixel gate around the prediction (0: off)"},
    {"threads", 'i', "1", "cascade worker threads"},
};

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

std::string flag_of(const std::string& name) {
    std::string f = "--" + name;
    std::replace(f.begin(), f.end(), '_', '-');
    return f;
}

bool parse_bool(const std::string& t, bool* out) {
    std::string v = t;
    std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (v == "1" || v == "true" || v == "yes" || v == "on") return *out = true, true;
    if (v == "0" || v == "false" || v == "no" || v == "off") return *out = false, true;
    return false;
}

bool parse_int(const std::string& t, int* out) {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(t.c_str(), &end, 10);
    if (t.empty() || *end != '\0' || errno != 0 || v < INT_MIN || v > INT_MAX) return false;
    *out = static_cast<int>(v);
    return true;
}

bool parse_float(const std::string& t, double* out) {
    std::istringstream s(t);
    s.imbue(std::locale::classic());
    double v = 0;
    s >> v;
    if (t.empty() || s.fail() || !s.eof() || !std::isfinite(v)) return false;
    *out = v;
    return true;
}

/// The value of one parameter as text checked against its type (the text is kept for uniformity).
void check_value(const Param& p, const std::string& where, const std::string& text) {
    bool b;
    int i;
    double f;
    const bool ok = p.type == 's' || (p.type == 'b' && parse_bool(text, &b)) || (p.type == 'i' && parse_int(text, &i)) ||
                    (p.type == 'f' && parse_float(text, &f));
    if (!ok) {
        const char* what = p.type == 'b' ? "true or false" : p.type == 'i' ? "an int" : "a float";
        throw UsageError(where + ": expected " + what + ", got '" + text + "'");
    }
}

struct Options {
    std::map<std::string, std::string> flags;  ///< given on the command line
    std::string node_name = "ahcc";
    bool delete_plan = false;
    std::vector<std::string> ros_args;         ///< name:=value remappings and _param:=value settings
};

void usage(FILE* to) {
    std::fprintf(to, "usage: ahcc_ros_node --plan FILE [options] [NAME:=VALUE ...]\n\n"
                     "The AHCC ball detector as a C++ ROS 1 node (the Python node is `ahcc ros`; `ahcc ros --native`\n"
                     "writes the plan of a model and starts this program). Each option is also a private ROS parameter\n"
                     "(_max_coast:=3); an option given here wins over the parameter, which wins over the default.\n\n");
    for (const Param& p : kParams) std::fprintf(to, "  %-22s %s (default '%s')\n", flag_of(p.name).c_str(), p.help, p.fallback);
    std::fprintf(to, "  %-22s ROS node name (default ahcc)\n  %-22s remove the plan file once it is read\n", "--node-name",
                 "--delete-plan");
}

Options parse_args(int argc, char** argv) {
    Options o;
    for (int k = 1; k < argc; ++k) {
        std::string a = argv[k];
        if (a.find(":=") != std::string::npos && a.rfind("--", 0) != 0) {
            o.ros_args.push_back(a);
            continue;
        }
        if (a == "-h" || a == "--help") {
            usage(stdout);
            std::exit(0);
        }
        if (a == "--delete-plan") {
            o.delete_plan = true;
            continue;
        }
        std::string value;
        const size_t eq = a.find('=');
        const std::string name = eq == std::string::npos ? a : a.substr(0, eq);
        const bool inline_value = eq != std::string::npos;
        const Param* p = nullptr;
        for (const Param& q : kParams)
            if (flag_of(q.name) == name) p = &q;
        if (!p && name != "--node-name") throw UsageError("unexpected argument '" + a + "' (see --help)");
        if (inline_value) {
            value = a.substr(eq + 1);
        } else {
            if (k + 1 >= argc) throw UsageError(name + ": expected a value");
            value = argv[++k];
        }
        if (!p) {
            o.node_name = value;
            continue;
        }
        check_value(*p, name, value);
        o.flags[p->name] = value;
    }
    return o;
}

/// A parameter's value: the flag, else the private ROS parameter (with the Python node's
/// conversions: a bool from its text, a float from an int), else the default.
std::string resolve(const Param& p, const Options& o, const ros::NodeHandle& pnh) {
    auto f = o.flags.find(p.name);
    if (f != o.flags.end()) return f->second;
    XmlRpc::XmlRpcValue v;
    if (!pnh.getParam(p.name, v)) return p.fallback;
    const std::string where = std::string("parameter ") + p.name;
    switch (v.getType()) {
        case XmlRpc::XmlRpcValue::TypeString: {
            const std::string s = static_cast<std::string>(v);
            if (p.type == 's' || p.type == 'b') {
                check_value(p, where, s);
                return s;
            }
            break;
        }
        case XmlRpc::XmlRpcValue::TypeBoolean:
            if (p.type == 'b') return static_cast<bool>(v) ? "true" : "false";
            break;
        case XmlRpc::XmlRpcValue::TypeInt:
            if (p.type == 'i' || p.type == 'f') return std::to_string(static_cast<int>(v));
            break;
        case XmlRpc::XmlRpcValue::TypeDouble:
            if (p.type == 'f') {
                std::ostringstream s;
                s.imbue(std::locale::classic());
                s.precision(17);
                s << static_cast<double>(v);
                return s.str();
            }
            break;
        default:
            break;
    }
    const char* what = p.type == 's' ? "a str" : p.type == 'b' ? "a bool" : p.type == 'i' ? "an int" : "a float";
    throw UsageError(where + " must be " + what + ", got " + v.toXml());
}

/// The image of a message as BGR (a view of its data for bgr8), or the reason it cannot be read
/// (the rules of ahcc_native.stream.sources.image_from_ros).
bool decode(const sensor_msgs::Image& m, cv::Mat* out, std::string* why) {
    int ch = 0;
    if (m.encoding == "bgr8" || m.encoding == "rgb8") {
        ch = 3;
    } else if (m.encoding == "mono8") {
        ch = 1;
    } else {
        *why = "encoding '" + m.encoding + "' is not supported (supported: bgr8, rgb8, mono8)";
        return false;
    }
    if (m.height < 1 || m.width < 1 || m.step < 1) {
        *why = "height, width and step must be >= 1, got " + std::to_string(m.height) + ", " + std::to_string(m.width) + ", " +
               std::to_string(m.step);
        return false;
    }
    const unsigned long long need_step = static_cast<unsigned long long>(m.width) * static_cast<unsigned long long>(ch);
    if (m.step < need_step) {
        *why = "step must be >= width * " + std::to_string(ch) + " = " + std::to_string(need_step) + " for " + m.encoding +
               ", got " + std::to_string(m.step);
        return false;
    }
    const unsigned long long bytes = static_cast<unsigned long long>(m.step) * m.height;
    if (m.data.size() != bytes) {
        *why = "data must hold step * height = " + std::to_string(bytes) + " bytes, got " + std::to_string(m.data.size());
        return false;
    }
    if (m.height > INT_MAX || m.width > INT_MAX / 3) {
        *why = "image too large";
        return false;
    }
    const cv::Mat rows(static_cast<int>(m.height), static_cast<int>(m.width), ch == 3 ? CV_8UC3 : CV_8UC1,
                       const_cast<uint8_t*>(m.data.data()), m.step);
    if (m.encoding == "mono8")
        cv::cvtColor(rows, *out, cv::COLOR_GRAY2BGR);
    else if (m.encoding == "rgb8")
        cv::cvtColor(rows, *out, cv::COLOR_RGB2BGR);
    else
        *out = rows;
    return true;
}

int round_half_even(double v) { return static_cast<int>(std::nearbyint(v)); }

/// ahcc_native.stream.sources.annotate: the windows, circles and scores, the track's cross, velocity and state.
cv::Mat annotate(const cv::Mat& img, const std::vector<ahcc::BallDetection>& dets, const ahcc::TrackOut& t) {
    cv::Mat out = img.clone();
    for (const ahcc::BallDetection& d : dets) {
        cv::rectangle(out, cv::Point(d.x, d.y), cv::Point(d.x + d.w, d.y + d.h), cv::Scalar(0, 255, 0), 2);
        cv::circle(out, cv::Point(round_half_even(d.cx), round_half_even(d.cy)), std::max(round_half_even(d.r), 1),
                   cv::Scalar(0, 0, 255), 2);
        char text[32];
        std::snprintf(text, sizeof text, "%.1f", d.score);
        cv::putText(out, text, cv::Point(d.x, std::max(d.y - 4, 10)), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 255, 255), 1);
    }
    if (t.state != ahcc::TrackState::lost) {
        const cv::Scalar colour = t.state == ahcc::TrackState::tracking ? cv::Scalar(0, 255, 255) : cv::Scalar(255, 0, 255);
        const cv::Point c(round_half_even(t.x), round_half_even(t.y));
        cv::drawMarker(out, c, colour, cv::MARKER_CROSS, 16, 2);
        cv::line(out, c, cv::Point(round_half_even(t.x + 10 * t.vx), round_half_even(t.y + 10 * t.vy)), colour, 1);
    }
    cv::putText(out, ahcc::track_state_name(t.state), cv::Point(4, out.rows - 6), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(255, 255, 255), 1);
    return out;
}

std::string json_ms(double v) {
    if (std::isnan(v)) return "null";
    char b[48];
    std::snprintf(b, sizeof b, "%.3f", v);
    return b;
}

class BallNode {
public:
    BallNode(ros::NodeHandle& nh, const ahcc::PlanDetector& detector, ahcc::Tracker& tracker, const std::string& image_topic,
             const std::string& ball_topic, const std::string& annotated_topic, bool publish_coasting)
        : detector_(detector), tracker_(tracker), publish_coasting_(publish_coasting) {
        pub_ = nh.advertise<geometry_msgs::PointStamped>(ball_topic, 100);
        if (!annotated_topic.empty()) pub_img_ = nh.advertise<sensor_msgs::Image>(annotated_topic, 2);
        worker_ = std::thread([this] { work(); });
        sub_ = nh.subscribe(image_topic, 1, &BallNode::callback, this, ros::TransportHints().tcpNoDelay());
    }

    void close() {
        sub_.shutdown();
        {
            std::lock_guard<std::mutex> lk(mu_);
            stop_ = true;
        }
        cv_.notify_all();
        if (worker_.joinable()) worker_.join();
    }

    std::string summary() const {
        std::ostringstream s;
        s << "{\"received\": " << received_ << ", \"processed\": " << processed_ << ", \"dropped_stale\": " << dropped_stale_
          << ", \"malformed\": " << malformed_ << ", \"errors\": " << errors_ << ", \"published\": " << published_
          << ", \"detect_ms_median\": " << json_ms(detect_ms_.percentile(50))
          << ", \"detect_ms_p95\": " << json_ms(detect_ms_.percentile(95))
          << ", \"receive_to_publish_ms_median\": " << json_ms(process_ms_.percentile(50))
          << ", \"receive_to_publish_ms_p95\": " << json_ms(process_ms_.percentile(95)) << "}";
        return s.str();
    }

private:
    void callback(const sensor_msgs::ImageConstPtr& msg) {
        const Clock::time_point t = Clock::now();
        {
            std::lock_guard<std::mutex> lk(mu_);
            ++received_;
            if (latest_) ++dropped_stale_;
            latest_ = msg;
            latest_t_ = t;
            latest_count_ = received_;
        }
        cv_.notify_one();
    }

    void work() {
        for (;;) {
            sensor_msgs::ImageConstPtr msg;
            Clock::time_point t_in;
            long long count = 0;
            {
                std::unique_lock<std::mutex> lk(mu_);
                cv_.wait(lk, [this] { return latest_ || stop_; });
                if (stop_) return;
                msg.swap(latest_);
                t_in = latest_t_;
                count = latest_count_;
            }
            const long long dt = std::max(count - last_count_, 1LL);
            last_count_ = count;
            try {
                process(*msg, t_in, static_cast<double>(dt));
            } catch (const std::exception& e) {  // a detector failure must not end the node
                ++errors_;
                ROS_ERROR_THROTTLE(5.0, "ahcc: frame failed: %s", e.what());
            }
        }
    }

    void process(const sensor_msgs::Image& msg, Clock::time_point t_in, double dt) {
        cv::Mat img;
        std::string why;
        if (!decode(msg, &img, &why)) {
            ++malformed_;
            ROS_WARN_THROTTLE(5.0, "ahcc: image dropped (%lld so far): %s", malformed_, why.c_str());
            return;
        }
        const Clock::time_point t0 = Clock::now();
        const std::vector<ahcc::BallDetection> dets = detector_.detect(img);
        detect_ms_.add(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        const ahcc::TrackOut track = tracker_.update(dets, dt);
        if (track.state == ahcc::TrackState::tracking || (track.state == ahcc::TrackState::coasting && publish_coasting_)) {
            geometry_msgs::PointStamped out;
            out.header = msg.header;
            out.point.x = track.x, out.point.y = track.y, out.point.z = track.r;
            pub_.publish(out);
            ++published_;
        }
        if (pub_img_) {
            const cv::Mat ann = annotate(img, dets, track);
            sensor_msgs::Image im;
            im.header = msg.header;
            im.height = static_cast<uint32_t>(ann.rows), im.width = static_cast<uint32_t>(ann.cols);
            im.encoding = "bgr8", im.is_bigendian = 0, im.step = static_cast<uint32_t>(ann.cols * 3);
            im.data.assign(ann.datastart, ann.dataend);
            pub_img_.publish(im);
        }
        ++processed_;
        process_ms_.add(std::chrono::duration<double, std::milli>(Clock::now() - t_in).count());
    }

    const ahcc::PlanDetector& detector_;
    ahcc::Tracker& tracker_;
    const bool publish_coasting_;
    ros::Publisher pub_, pub_img_;
    ros::Subscriber sub_;
    std::thread worker_;
    std::mutex mu_;
    std::condition_variable cv_;
    sensor_msgs::ImageConstPtr latest_;
    Clock::time_point latest_t_;
    long long latest_count_ = 0, last_count_ = 0;
    bool stop_ = false;
    long long received_ = 0, dropped_stale_ = 0;                           // the callback's (under mu_)
    long long processed_ = 0, malformed_ = 0, errors_ = 0, published_ = 0;  // the worker's
    ahcc::LatencyStats detect_ms_, process_ms_;  // fixed memory, however long the node runs
};

/// The plan path from --plan or a `_plan:=FILE` argument (before the master is up), or "".
std::string early_plan(const Options& o) {
    auto f = o.flags.find("plan");
    if (f != o.flags.end()) return f->second;
    for (const std::string& a : o.ros_args)
        if (a.rfind("_plan:=", 0) == 0) return a.substr(7);
    return "";
}

std::unique_ptr<ahcc::PlanDetector> load_plan(const std::string& path, bool remove) {
    if (path.empty()) throw UsageError("no plan: pass --plan FILE (`ahcc ros --native` writes one from a model)");
    ahcc::Plan plan;
    try {
        plan = ahcc::read_plan(path);
    } catch (...) {
        if (remove) std::remove(path.c_str());
        throw;
    }
    if (remove) std::remove(path.c_str());
    return std::make_unique<ahcc::PlanDetector>(std::move(plan));
}

int run(int argc, char** argv) {
    const Options o = parse_args(argc, argv);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::unique_ptr<ahcc::PlanDetector> detector;
    const std::string plan_path = early_plan(o);
    if (!plan_path.empty()) detector = load_plan(plan_path, o.delete_plan);

    std::vector<std::string> args = {argv[0]};
    args.insert(args.end(), o.ros_args.begin(), o.ros_args.end());
    std::vector<char*> rargv;
    for (std::string& a : args) rargv.push_back(&a[0]);
    int rargc = static_cast<int>(rargv.size());
    ros::init(rargc, rargv.data(), o.node_name, ros::init_options::NoSigintHandler);
    bool waited = false;
    while (!g_stop.load() && !ros::master::check()) {
        if (!waited) std::fprintf(stderr, "ahcc_ros_node: waiting for the ROS master at %s\n", ros::master::getURI().c_str());
        waited = true;
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    if (g_stop.load()) return 0;
    ros::NodeHandle nh, pnh("~");
    std::map<std::string, std::string> p;
    for (const Param& q : kParams) p[q.name] = resolve(q, o, pnh);
    if (!detector) detector = load_plan(p["plan"], o.delete_plan);
    bool coasting = true;
    parse_bool(p["publish_coasting"], &coasting);
    ahcc::TrackerParams tp;
    int threads = 1;
    parse_int(p["max_coast"], &tp.max_coast);
    parse_float(p["gate"], &tp.gate);
    parse_float(p["max_distance"], &tp.max_distance);
    parse_int(p["threads"], &threads);
    if (tp.max_coast < 0) throw UsageError("parameter max_coast must be >= 0, got " + p["max_coast"]);
    if (!(tp.gate > 0)) throw UsageError("parameter gate must be > 0, got " + p["gate"]);
    if (tp.max_distance < 0) throw UsageError("parameter max_distance must be >= 0, got " + p["max_distance"]);
    if (threads < 1) throw UsageError("parameter threads must be >= 1, got " + p["threads"]);
    detector->set_num_threads(threads);
    ahcc::Tracker tracker(tp);

    BallNode node(nh, *detector, tracker, p["image_topic"], p["ball_topic"], p["annotated_topic"], coasting);
    ros::AsyncSpinner spinner(1);
    spinner.start();
    const std::string also = p["annotated_topic"].empty() ? "" : " (+ " + p["annotated_topic"] + ")";
    ROS_INFO("ahcc: %s -> %s%s, plan of model %s (C++ node)", p["image_topic"].c_str(), p["ball_topic"].c_str(), also.c_str(),
             detector->plan().name.c_str());
    while (!g_stop.load() && ros::ok()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    node.close();
    spinner.stop();
    const std::string summary = node.summary();
    ROS_INFO("ahcc: stopped: %s", summary.c_str());
    ros::shutdown();
    std::printf("{\"ahcc_ros\": %s}\n", summary.c_str());
    std::fflush(stdout);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "ahcc_ros_node: %s\n", e.what());
        return 2;
    }
}
