// The plan file (plan.hpp): a line-oriented reader, and the Python Detector's per-frame choices.
#include "ahcc/stream/plan.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "ahcc/pipeline/colour_lut.hpp"
#include "ahcc/pipeline/field_mask.hpp"
#include "ahcc/pipeline/hsv_mask.hpp"
#include "ahcc/pipeline/median_value.hpp"

namespace ahcc {
namespace {

constexpr const char* kHeader = "ahcc-plan 1";
/// Python's ANALYSIS_PIXELS (pipeline/detector.py).
constexpr long long kAnalysisPixels = 640LL * 480LL;

const std::set<std::string> kCascadeArrays = {"stage_thresholds", "stage_tree_counts", "tree_node_counts", "node_left",
                                              "node_right", "node_feature", "node_threshold", "node_subset",
                                              "leaf_values", "rects", "weights", "tilted"};
const std::set<std::string> kKeys = {"name", "stages", "cascade", "ball", "colour_lut", "field", "field_hue_floor",
                                     "margin", "min_radius", "max_radius", "min_blob_area", "scale_factor",
                                     "min_neighbors", "num_threads", "hough_param1", "hough_param2", "candidates",
                                     "scorer", "min_score", "max_balls", "grouping", "box", "analysis_scale",
                                     "border"};

/// One `key value...` line: its tokens after the key, its number and its raw remainder.
struct Line {
    int number = 0;
    std::vector<std::string> tokens;
    std::string rest;
};

class Reader {
public:
    Reader(std::map<std::string, Line> lines, std::string source) : lines_(std::move(lines)), source_(std::move(source)) {}

    [[noreturn]] void fail(const Line& l, const std::string& what) const {
        throw std::runtime_error(source_ + ":" + std::to_string(l.number) + ": " + what);
    }
    [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(source_ + ": " + what); }

    bool has(const std::string& key) const { return lines_.count(key) != 0; }

    /// The line of `key` with exactly `n` values (n < 0: any number), taken out of the unread set.
    const Line& take(const std::string& key, int n = -1) {
        auto it = lines_.find(key);
        if (it == lines_.end()) fail("missing key '" + key + "'");
        taken_.insert(key);
        const Line& l = it->second;
        if (n >= 0 && static_cast<int>(l.tokens.size()) != n)
            fail(l, key + ": expected " + std::to_string(n) + " value(s), got " + std::to_string(l.tokens.size()));
        return l;
    }

    void check_all_read() const {
        for (const auto& kv : lines_)
            if (!taken_.count(kv.first)) fail(kv.second, "unexpected key '" + kv.first + "'");
    }

    long long integer(const Line& l, const std::string& tok, const std::string& what, long long lo, long long hi) const {
        long long v = 0;
        const char* b = tok.data();
        const char* e = b + tok.size();
        auto r = std::from_chars(b, e, v);
        if (r.ec != std::errc() || r.ptr != e) fail(l, what + ": not an integer: '" + tok + "'");
        if (v < lo || v > hi) fail(l, what + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + tok);
        return v;
    }

    double real(const Line& l, const std::string& tok, const std::string& what, double lo, double hi) const {
        double v = 0;
        const char* b = tok.data();
        const char* e = b + tok.size();
        auto r = std::from_chars(b, e, v);
        if (r.ec != std::errc() || r.ptr != e || std::isnan(v)) fail(l, what + ": not a number: '" + tok + "'");
        if (!(v >= lo && v <= hi)) fail(l, what + " is out of range: " + tok);
        return v;
    }

    bool flag(const Line& l, const std::string& tok, const std::string& what) const {
        if (tok == "0") return false;
        if (tok == "1") return true;
        fail(l, what + " must be 0 or 1, got '" + tok + "'");
    }

    long long int_key(const std::string& key, long long lo, long long hi) {
        const Line& l = take(key, 1);
        return integer(l, l.tokens[0], key, lo, hi);
    }

    double real_key(const std::string& key, double lo, double hi) {
        const Line& l = take(key, 1);
        return real(l, l.tokens[0], key, lo, hi);
    }

    /// `key count v...`, each value parsed by `parse`.
    template <typename T, typename F>
    std::vector<T> array(const std::string& key, F parse) {
        const Line& l = take(key);
        if (l.tokens.empty()) fail(l, key + ": expected a count");
        const long long n = integer(l, l.tokens[0], key + " count", 0, 100000000);
        if (static_cast<long long>(l.tokens.size()) != n + 1)
            fail(l, key + ": the count says " + std::to_string(n) + " values, the line has " + std::to_string(l.tokens.size() - 1));
        std::vector<T> out;
        out.reserve(static_cast<size_t>(n));
        for (size_t i = 1; i < l.tokens.size(); ++i) out.push_back(parse(l, l.tokens[i]));
        return out;
    }

    HsvRange range(const Line& l, size_t at, const std::string& what) const {
        if (l.tokens.size() < at + 6) fail(l, what + ": expected 6 bounds (H S V lower, H S V upper)");
        HsvRange r{};
        for (int c = 0; c < 3; ++c) {
            const long long top = c == 0 ? 179 : 255;
            r.lower[c] = static_cast<uint8_t>(integer(l, l.tokens[at + static_cast<size_t>(c)], what + " lower bound", 0, top));
            r.upper[c] = static_cast<uint8_t>(integer(l, l.tokens[at + 3 + static_cast<size_t>(c)], what + " upper bound", 0, top));
        }
        for (int c = 1; c < 3; ++c)
            if (r.lower[c] > r.upper[c]) fail(l, what + ": a lower S or V bound above its upper bound");
        return r;
    }

private:
    std::map<std::string, Line> lines_;
    std::set<std::string> taken_;
    std::string source_;
};

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

void read_cascade(Reader& rd, Plan& plan) {
    const Line& c = rd.take("cascade");
    if (c.tokens.size() == 1 && c.tokens[0] == "none") {
        for (const std::string& k : kCascadeArrays)
            if (rd.has(k)) rd.fail(rd.take(k), "'" + k + "' given with 'cascade none'");
        plan.has_cascade = false;
        return;
    }
    if (c.tokens.size() != 3 || (c.tokens[0] != "HAAR" && c.tokens[0] != "LBP"))
        rd.fail(c, "cascade: expected 'none' or 'HAAR|LBP WIDTH HEIGHT'");
    CascadeData& d = plan.cascade;
    d.feature_type = c.tokens[0] == "HAAR" ? FeatureType::haar : FeatureType::lbp;
    d.window_width = static_cast<int>(rd.integer(c, c.tokens[1], "cascade width", 1, 4096));
    d.window_height = static_cast<int>(rd.integer(c, c.tokens[2], "cascade height", 1, 4096));
    auto i32 = [&rd](const Line& l, const std::string& t) {
        return static_cast<int>(rd.integer(l, t, "value", INT32_MIN, INT32_MAX));
    };
    // a float32 written as the double of its exact value comes back exactly
    auto f32 = [&rd](const Line& l, const std::string& t) { return static_cast<float>(rd.real(l, t, "value", -3.4e38, 3.4e38)); };
    d.stage_thresholds = rd.array<float>("stage_thresholds", f32);
    d.stage_tree_counts = rd.array<int>("stage_tree_counts", i32);
    d.tree_node_counts = rd.array<int>("tree_node_counts", i32);
    d.node_left = rd.array<int>("node_left", i32);
    d.node_right = rd.array<int>("node_right", i32);
    d.node_feature = rd.array<int>("node_feature", i32);
    d.node_threshold = rd.array<float>("node_threshold", f32);
    d.node_subset = rd.array<int32_t>("node_subset", i32);
    d.leaf_values = rd.array<float>("leaf_values", f32);
    d.rects = rd.array<int>("rects", i32);
    d.weights = rd.array<float>("weights", f32);
    d.tilted = rd.array<uint8_t>("tilted", [&rd](const Line& l, const std::string& t) { return static_cast<uint8_t>(rd.flag(l, t, "tilted")); });
    plan.has_cascade = true;
}

}  // namespace

Plan parse_plan(const std::string& text, const std::string& source) {
    std::istringstream in(text);
    std::string raw;
    std::map<std::string, Line> lines;
    int number = 0;
    bool header = false;
    while (std::getline(in, raw)) {
        ++number;
        if (!raw.empty() && raw.back() == '\r') raw.pop_back();
        if (!header) {
            if (raw != kHeader)
                throw std::runtime_error(source + ":" + std::to_string(number) + ": not a plan (the first line must be '" + kHeader + "')");
            header = true;
            continue;
        }
        const size_t first = raw.find_first_not_of(" \t");
        if (first == std::string::npos || raw[first] == '#') continue;
        std::istringstream words(raw.substr(first));
        Line l;
        l.number = number;
        std::string key;
        words >> key;
        if (!kKeys.count(key) && !kCascadeArrays.count(key))
            throw std::runtime_error(source + ":" + std::to_string(number) + ": unknown key '" + key + "'");
        if (lines.count(key))
            throw std::runtime_error(source + ":" + std::to_string(number) + ": key '" + key + "' repeated (first on line " +
                                     std::to_string(lines[key].number) + ")");
        const size_t after = raw.find_first_not_of(" \t", first + key.size());
        l.rest = after == std::string::npos ? "" : raw.substr(after);
        for (std::string t; words >> t;) l.tokens.push_back(t);
        lines.emplace(key, std::move(l));
    }
    if (!header) throw std::runtime_error(source + ": empty (the first line must be '" + std::string(kHeader) + "')");

    Reader rd(std::move(lines), source);
    Plan plan;
    plan.name = rd.take("name").rest;
    PipelineParams& p = plan.params;
    {
        const Line& l = rd.take("stages");
        p.use_hull = p.use_hsv = p.use_cascade = p.use_hough = false;
        for (const std::string& s : l.tokens) {
            bool* slot = s == "hull" ? &p.use_hull : s == "hsv" ? &p.use_hsv : s == "cascade" ? &p.use_cascade
                       : s == "hough" ? &p.use_hough : nullptr;
            if (!slot) rd.fail(l, "stages: unknown stage '" + s + "' (known: hull hsv cascade hough)");
            if (*slot) rd.fail(l, "stages: '" + s + "' repeated");
            *slot = true;
        }
        if (!p.use_hsv && !p.use_cascade) rd.fail(l, "stages must include 'cascade' or 'hsv'");
    }
    read_cascade(rd, plan);
    if (p.use_cascade != plan.has_cascade)
        rd.fail(rd.take("cascade"), p.use_cascade ? "the cascade stage needs a cascade" : "a cascade without the cascade stage");
    {
        const Line& l = rd.take("ball");
        if (!l.tokens.empty() && l.tokens[0] == "fixed" && l.tokens.size() == 7) {
            plan.ball_choice = BallChoice::fixed;
            plan.ball = rd.range(l, 1, "ball");
        } else if (!l.tokens.empty() && l.tokens[0] == "auto" && l.tokens.size() == 14) {
            plan.ball_choice = BallChoice::automatic;
            plan.switch_v = static_cast<int>(rd.integer(l, l.tokens[1], "ball switch_v", 0, 255));
            plan.indoor = rd.range(l, 2, "ball indoor");
            plan.outdoor = rd.range(l, 8, "ball outdoor");
            plan.ball = plan.indoor;
        } else {
            rd.fail(l, "ball: expected 'fixed' and 6 bounds, or 'auto', switch_v and 12 bounds (indoor, outdoor)");
        }
    }
    {
        const Line& l = rd.take("colour_lut");
        if (l.tokens.size() == 1 && l.tokens[0] == "none") {
            plan.colour_lut.clear();
        } else if (l.tokens.size() == 2 && l.tokens[0] == "hex" && l.tokens[1].size() == 2 * static_cast<size_t>(kColourLutSize)) {
            plan.colour_lut.resize(kColourLutSize);
            const std::string& h = l.tokens[1];
            for (int i = 0; i < kColourLutSize; ++i) {
                const int a = hex_digit(h[2 * static_cast<size_t>(i)]), b = hex_digit(h[2 * static_cast<size_t>(i) + 1]);
                if (a < 0 || b < 0) rd.fail(l, "colour_lut: not a hexadecimal digit at cell " + std::to_string(i));
                plan.colour_lut[static_cast<size_t>(i)] = static_cast<uint8_t>(16 * a + b);
            }
        } else {
            rd.fail(l, "colour_lut: expected 'none' or 'hex' and " + std::to_string(2 * kColourLutSize) + " hexadecimal digits");
        }
    }
    {
        const Line& l = rd.take("field", 6);
        plan.field = rd.range(l, 0, "field");
    }
    plan.field_hue_floor = static_cast<int>(rd.int_key("field_hue_floor", 0, 179));
    p.field_params.margin = static_cast<int>(rd.int_key("margin", 0, 100000));
    p.min_radius = static_cast<int>(rd.int_key("min_radius", 1, 1000000));
    p.max_radius = static_cast<int>(rd.int_key("max_radius", p.min_radius, 1000000));
    p.min_blob_area = static_cast<int>(rd.int_key("min_blob_area", 1, 1LL << 40));
    p.scale_factor = rd.real_key("scale_factor", 1.0 + 1e-9, 100.0);
    p.min_neighbors = static_cast<int>(rd.int_key("min_neighbors", 0, 1000000));
    p.num_threads = static_cast<int>(rd.int_key("num_threads", 1, 1024));
    p.hough_param1 = rd.real_key("hough_param1", 1.0, 1e6);
    p.hough_param2 = rd.real_key("hough_param2", 1.0, 1e6);
    {
        const Line& l = rd.take("candidates");  // a seventh value (tiles) came later: without it, 0
        if (l.tokens.size() != 6 && l.tokens.size() != 7)
            rd.fail(l, "candidates: expected 6 or 7 value(s), got " + std::to_string(l.tokens.size()));
        CandidateRule& c = p.candidates;
        c.colour = rd.flag(l, l.tokens[0], "candidates colour");
        c.not_field = rd.flag(l, l.tokens[1], "candidates not_field");
        c.density = rd.real(l, l.tokens[2], "candidates density", 0.0, 1.0);
        c.enlarge = rd.real(l, l.tokens[3], "candidates enlarge", 1.0, 8.0);
        c.max_windows = rd.real(l, l.tokens[4], "candidates max_windows", 0.0, 1e15);
        c.compact = rd.flag(l, l.tokens[5], "candidates compact");
        c.tiles = l.tokens.size() == 7 && rd.flag(l, l.tokens[6], "candidates tiles");
        if (p.use_hsv && !c.colour && !c.not_field) rd.fail(l, "the candidate rule must take colour or not-field pixels");
    }
    {
        const Line& l = rd.take("scorer");
        if (l.tokens.empty()) rd.fail(l, "scorer: expected a weight count");
        const long long n = rd.integer(l, l.tokens[0], "scorer weight count", 0, kScoreFeatures);
        if (n != 0 && n != kScoreFeatures) rd.fail(l, "scorer: 0 or " + std::to_string(kScoreFeatures) + " weights");
        if (static_cast<long long>(l.tokens.size()) != n + 2) rd.fail(l, "scorer: expected the weights and a bias");
        p.scorer.weights.clear();
        for (long long i = 0; i < n; ++i) p.scorer.weights.push_back(rd.real(l, l.tokens[static_cast<size_t>(i + 1)], "scorer weight", -1e12, 1e12));
        p.scorer.bias = rd.real(l, l.tokens[static_cast<size_t>(n + 1)], "scorer bias", -1e12, 1e12);
    }
    p.min_score = rd.real_key("min_score", -1e12, 1e12);
    p.max_balls = static_cast<int>(rd.int_key("max_balls", 0, 1000000));
    {
        const Line& l = rd.take("grouping", 1);
        if (l.tokens[0] != "greedy" && l.tokens[0] != "opencv") rd.fail(l, "grouping must be 'greedy' or 'opencv'");
        p.greedy_groups = l.tokens[0] == "greedy";
    }
    if (rd.has("box")) {  // a plan written before the key: the best window
        const Line& l = rd.take("box", 1);
        if (l.tokens[0] != "best" && l.tokens[0] != "mean") rd.fail(l, "box must be 'best' or 'mean'");
        p.mean_box = l.tokens[0] == "mean";
    }
    plan.analysis_scale = static_cast<int>(rd.int_key("analysis_scale", 0, 64));
    plan.border = static_cast<int>(rd.int_key("border", 0, 512));
    rd.check_all_read();
    return plan;
}

Plan read_plan(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw std::runtime_error(path + ": cannot be read");
    std::ostringstream s;
    s << f.rdbuf();
    if (f.bad()) throw std::runtime_error(path + ": read error");
    return parse_plan(s.str(), path);
}

int analysis_scale_for(int height, int width, int min_size) {
    if (height < 1 || width < 1) throw std::invalid_argument("analysis_scale_for: sizes must be >= 1");
    if (min_size < 0) throw std::invalid_argument("analysis_scale_for: min_size must be >= 0");
    long long f = 1;
    const long long px = 4LL * height * width;
    while ((2 * f + 1) * (2 * f + 1) * kAnalysisPixels <= px) ++f;
    if (min_size > 0 && f > 1) {  // the smallest band's grid no finer in frame pixels than at full resolution
        const long long full = std::max(1, min_size / 4);
        while (f * std::max(1LL, std::max(min_size / f, 1LL) / 4) < full) ++f;
    }
    return static_cast<int>(std::max(1LL, std::min({f, static_cast<long long>(height), static_cast<long long>(width)})));
}

PlanDetector::PlanDetector(Plan plan) : plan_(std::move(plan)) {
    if (plan_.has_cascade) cascade_ = std::make_unique<Cascade>(plan_.cascade);
    if (!plan_.colour_lut.empty() && plan_.colour_lut.size() != static_cast<size_t>(kColourLutSize))
        throw std::invalid_argument("plan: the colour table must hold " + std::to_string(kColourLutSize) + " cells");
}

PlanDetector::~PlanDetector() = default;

void PlanDetector::set_num_threads(int n) {
    if (n < 1) throw std::invalid_argument("num_threads must be >= 1");
    plan_.params.num_threads = n;
}

HsvRange PlanDetector::field_for(const cv::Mat& bgr) const {
    const HsvRange& fp = plan_.field;
    const int floor = plan_.field_hue_floor;
    if (floor == 0 || floor >= fp.lower[0] || fp.lower[0] > fp.upper[0]) return fp;
    const int hue = turf_hue(bgr);
    const int lo = hue < 0 ? fp.lower[0] : std::min(static_cast<int>(fp.lower[0]), std::max(floor, hue - 4));
    HsvRange out = fp;
    out.lower[0] = static_cast<uint8_t>(lo);
    return out;
}

std::vector<BallDetection> PlanDetector::detect(const cv::Mat& bgr) const {
    if (bgr.type() != CV_8UC3 || bgr.empty()) throw std::invalid_argument("frame must be a non-empty uint8 (H, W, 3) image");
    PipelineParams p = plan_.params;
    if (!plan_.colour_lut.empty()) {
        p.colour_lut = plan_.colour_lut.data();
        p.ball = plan_.ball;  // unused beside the table
    } else {
        p.ball = plan_.ball_choice == BallChoice::automatic ? (median_value(bgr) > plan_.switch_v ? plan_.outdoor : plan_.indoor)
                                                             : plan_.ball;
    }
    p.analysis_scale = plan_.analysis_scale == 0 ? analysis_scale_for(bgr.rows, bgr.cols, 2 * plan_.params.min_radius)
                                                 : std::min({plan_.analysis_scale, bgr.rows, bgr.cols});
    const int P = plan_.border;
    if (P == 0) {
        p.field = field_for(bgr);
        return detect_balls(bgr, cascade_.get(), p);
    }
    // Detector.detect with a border: the pipeline on the frame inside P black pixels, then boxes
    // clipped to the frame (one wholly outside it dropped) and circles shifted (detector._unpad)
    cv::Mat padded;
    cv::copyMakeBorder(bgr, padded, P, P, P, P, cv::BORDER_CONSTANT, cv::Scalar::all(0));
    p.field = field_for(padded);
    std::vector<BallDetection> out;
    for (const BallDetection& d : detect_balls(padded, cascade_.get(), p)) {
        const int x0 = std::max(d.x - P, 0), y0 = std::max(d.y - P, 0);
        const int x1 = std::min(d.x + d.w - P, bgr.cols), y1 = std::min(d.y + d.h - P, bgr.rows);
        if (x1 > x0 && y1 > y0) out.push_back({x0, y0, x1 - x0, y1 - y0, d.cx - P, d.cy - P, d.r, d.score});
    }
    return out;
}

}  // namespace ahcc
