// The AHCC pipeline in one native call. python/ahcc_native/reference/pipeline.py states the same data
// flow stage by stage on the NumPy kernels (Detector._run), so the integer rules below (bands, crops,
// size limits, clipping, window order) are exactly the Python ones.
#include "ahcc/pipeline/pipeline.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "ahcc/engine/group_rectangles.hpp"
#include "ahcc/engine/resize.hpp"
#include "ahcc/pipeline/hough.hpp"
#include "ahcc/pipeline/morphology.hpp"
#include "ahcc/pipeline/run_labels.hpp"

namespace ahcc {
namespace {

// 8-connected blobs of non-zero pixels with at least `min_area` pixels, sorted by (y, x, w, h).
std::vector<cv::Rect> blobs_of(const cv::Mat& cand, int min_area) {
    std::vector<Run> runs;
    std::vector<Component> comps;
    run_labels(cand, runs, comps);
    std::vector<cv::Rect> out;
    for (const Component& c : comps)
        if (c.area >= min_area) out.emplace_back(c.x0, c.y0, c.x1 - c.x0 + 1, c.y1 - c.y0 + 1);
    std::sort(out.begin(), out.end(), [](const cv::Rect& a, const cv::Rect& b) {
        if (a.y != b.y) return a.y < b.y;
        if (a.x != b.x) return a.x < b.x;
        if (a.width != b.width) return a.width < b.width;
        return a.height < b.height;
    });
    return out;
}

// Rectangles clipped to the image; empty ones dropped.
std::vector<cv::Rect> clipped(const std::vector<cv::Rect>& rects, cv::Size size) {
    std::vector<cv::Rect> out;
    for (const cv::Rect& r : rects) {
        const int x0 = std::max(r.x, 0), y0 = std::max(r.y, 0);
        const int x1 = std::min(r.x + r.width, size.width), y1 = std::min(r.y + r.height, size.height);
        if (x1 > x0 && y1 > y0) out.emplace_back(x0, y0, x1 - x0, y1 - y0);
    }
    return out;
}

// For each grouped window, the raw windows similar to it (OpenCV's rule), at least 1.
std::vector<int> similar_counts(const std::vector<cv::Rect>& groups, const std::vector<cv::Rect>& raw, double eps) {
    std::vector<int> counts(groups.size(), 0);
    for (size_t g = 0; g < groups.size(); ++g) {
        const cv::Rect& a = groups[g];
        int c = 0;
        for (const cv::Rect& b : raw) {
            const double delta = eps * (std::min(a.width, b.width) + std::min(a.height, b.height)) * 0.5;
            c += std::abs(a.x - b.x) <= delta && std::abs(a.y - b.y) <= delta &&
                 std::abs(a.x + a.width - b.x - b.width) <= delta && std::abs(a.y + a.height - b.y - b.height) <= delta;
        }
        counts[g] = std::max(c, 1);
    }
    return counts;
}

// Whether a pyramid of `win` windows on an image of `img` pixels has a level whose window width lies
// in [lo, hi] (Cascade's scale list: factors multiplied in double, sizes rounded from float).
bool level_fits(cv::Size img, cv::Size win, double scale_factor, int lo, int hi) {
    for (double f = 1.0;; f *= scale_factor) {
        if (!(win.width * f <= img.width + 1.0) || !(win.height * f <= img.height + 1.0)) return false;
        if (std::lrint(win.width * f) > img.width || std::lrint(win.height * f) > img.height) return false;
        const long ww = std::lrint(static_cast<float>(win.width) * static_cast<float>(f));
        if (ww > hi) return false;
        if (ww >= lo) return true;
    }
}

// Cosines and sines of the score features' 16 angles and of their half-step offsets.
struct Angles {
    double c[2][16], s[2][16];
    Angles() {
        for (int o = 0; o < 2; ++o)
            for (int k = 0; k < 16; ++k) {
                const double t = (k + 0.5 * o) * (2.0 * M_PI / 16.0);
                c[o][k] = std::cos(t), s[o][k] = std::sin(t);
            }
    }
};

// A mask of the analysis image at scale f, upsampled to rows x cols: pixel (y, x) takes (y / f, x / f).
// Written run by run (a band's mask is mostly one run of zeros a row), each row copied f - 1 times.
cv::Mat upsampled(const cv::Mat& small, int f, int rows, int cols) {
    if (f == 1 || small.empty()) return small;
    cv::Mat out(rows, cols, CV_8UC1);
    for (int y0 = 0; y0 < rows; y0 += f) {
        const uint8_t* s = small.ptr<uint8_t>(y0 / f);
        uint8_t* d = out.ptr<uint8_t>(y0);
        for (int j = 0, n = small.cols; j < n;) {
            int k = j + 1;
            while (k < n && s[k] == s[j]) ++k;
            std::memset(d + j * f, s[j], static_cast<size_t>(std::min(k * f, cols) - j * f));
            j = k;
        }
        for (int y = y0 + 1; y < std::min(y0 + f, rows); ++y) std::memcpy(out.ptr<uint8_t>(y), d, static_cast<size_t>(cols));
    }
    return out;
}

// The raw windows of one band: sizes from the cascade's window up on the frame; sizes below it on
// crops of the band's boxes enlarged by up to `enlarge`, mapped back to the frame.
void scan_band(const Cascade& cascade, const cv::Mat& gray, const CandidateBand& band, const PipelineParams& p,
               std::vector<cv::Rect>& raw) {
    const cv::Size win = cascade.window_size();
    DetectParams dp;
    dp.scale_factor = p.scale_factor;
    dp.min_neighbors = 0;
    dp.num_threads = p.num_threads;
    dp.mask_scale = band.mask_scale;
    const int lo = std::max(band.min_size, win.width), hi = band.max_size;
    if (lo <= hi && level_fits(gray.size(), win, p.scale_factor, lo, hi)) {
        dp.min_size = cv::Size(lo, 0);
        dp.max_size = cv::Size(hi, gray.rows);
        const std::vector<cv::Rect> r = cascade.detect_multi_scale(gray, dp, band.mask);
        raw.insert(raw.end(), r.begin(), r.end());
    }
    const double k = std::min(p.candidates.enlarge, static_cast<double>(win.width) / band.min_size);
    const int top = std::min(band.max_size, win.width - 1);  // largest size the crops serve
    if (!(k > 1.0) || top < band.min_size) return;
    // Enlarged crops are for small groups of candidates (far balls): a group's box longer than 12
    // times the largest size served (a field line, a robot, with a far ball on it) is left out, or
    // with the rule's `tiles` cut into tiles of 4 times that size, each shrunk to its own cells; the
    // boxes taken smallest first add up to at most a quarter of the frame (enlarging a big area costs
    // more than the rest of the frame).
    const int grow = top / 2 + 2;
    std::vector<cv::Rect> boxes;
    for (const cv::Rect& b : band_boxes(band, grow)) {
        if (std::max(b.width, b.height) <= 12 * top) {
            boxes.push_back(b);
        } else if (p.candidates.tiles) {
            const std::vector<cv::Rect> tiles = box_tiles(band, b, 4 * top, grow);
            boxes.insert(boxes.end(), tiles.begin(), tiles.end());
        }
    }
    std::stable_sort(boxes.begin(), boxes.end(), [](const cv::Rect& a, const cv::Rect& b) { return a.area() < b.area(); });
    const long budget = static_cast<long>(gray.rows) * gray.cols / 4;
    long used = 0;
    for (const cv::Rect& b : boxes) {
        if (used + b.area() > budget) break;
        used += b.area();
        const int uw = static_cast<int>(std::lround(b.width * k)), uh = static_cast<int>(std::lround(b.height * k));
        const int mw = static_cast<int>(static_cast<long>(top) * uw / b.width);  // `top` in crop pixels
        if (uw < win.width || uh < win.height || mw < win.width) continue;
        const cv::Mat up = resize_linear_exact(gray(b), cv::Size(uw, uh));
        cv::Mat mask(uh, uw, CV_8UC1);
        std::vector<int> col(static_cast<size_t>(uw));
        for (int X = 0; X < uw; ++X)
            col[static_cast<size_t>(X)] = (b.x + static_cast<int>(static_cast<long>(X) * b.width / uw)) / band.mask_scale;
        for (int Y = 0; Y < uh; ++Y) {
            const uint8_t* src = band.mask_row(b.y + static_cast<int>(static_cast<long>(Y) * b.height / uh));
            uint8_t* dst = mask.ptr<uint8_t>(Y);
            for (int X = 0; X < uw; ++X) dst[X] = src[col[static_cast<size_t>(X)]];
        }
        if (!level_fits(up.size(), win, p.scale_factor, win.width, mw)) continue;
        dp.min_size = win;
        dp.max_size = cv::Size(mw, uh);
        dp.mask_scale = 1;
        const double fx = static_cast<double>(b.width) / uw, fy = static_cast<double>(b.height) / uh;
        for (const cv::Rect& r : cascade.detect_multi_scale(up, dp, mask)) {
            raw.emplace_back(b.x + static_cast<int>(std::lround(r.x * fx)), b.y + static_cast<int>(std::lround(r.y * fy)),
                             std::max(1, static_cast<int>(std::lround(r.width * fx))),
                             std::max(1, static_cast<int>(std::lround(r.height * fy))));
        }
    }
}

}  // namespace

cv::Mat analysis_image(const cv::Mat& frame, int f) {
    if (f < 1) throw std::invalid_argument("analysis scale must be >= 1");
    if (frame.type() != CV_8UC3 || frame.empty()) throw std::invalid_argument("frame must be a non-empty uint8 (H, W, 3) image");
    if (f == 1) return frame;
    const int H = frame.rows, W = frame.cols, h = (H + f - 1) / f, w = (W + f - 1) / f;
    cv::Mat out(h, w, CV_8UC3);
    // the columns j with f j + f / 2 <= W - 1 (none when f / 2 > W - 1, a scale past the frame's width)
    const int inner = W - 1 < f / 2 ? 0 : std::min(w, (W - 1 - f / 2) / f + 1);
    for (int i = 0; i < h; ++i) {
        const uint8_t* s = frame.ptr<uint8_t>(std::min(f * i + f / 2, H - 1));
        uint8_t* d = out.ptr<uint8_t>(i);
        const uint8_t* px = s + 3 * (f / 2);
        // four bytes a pixel, the fourth overwritten by the next pixel (or by the loop after this one);
        // the last inner pixel may be the row's last, whose fourth byte is past the row
        int j = 0;
        for (; j + 1 < inner; ++j, d += 3, px += 3 * f) std::memcpy(d, px, 4);
        for (; j < inner; ++j, d += 3, px += 3 * f) d[0] = px[0], d[1] = px[1], d[2] = px[2];
        for (; j < w; ++j, d += 3) {  // past the frame's last column: the last column
            const uint8_t* last = s + 3 * (W - 1);
            d[0] = last[0], d[1] = last[1], d[2] = last[2];
        }
    }
    return out;
}

std::vector<double> score_features(const cv::Rect& w, int neighbours, double support, const cv::Mat& gray,
                                   const cv::Mat& ball_mask, const cv::Mat& field_mask, int mask_scale) {
    if (mask_scale < 1) throw std::invalid_argument("score_features: mask_scale must be >= 1");
    static const Angles A;
    static const double disc_r[4] = {0.15, 0.35, 0.55, 0.75}, ring_r[4] = {1.15, 1.3, 1.45, 1.6};
    const double cx = w.x + w.width / 2.0, cy = w.y + w.height / 2.0, R = w.width / 2.0;
    struct Acc {
        int n = 0, ball = 0, field = 0;
        double sum = 0, sq = 0;
    } disc, ring;
    const auto sample = [&](const double* radii, Acc& acc) {
        for (int i = 0; i < 4; ++i)
            for (int k = 0; k < 16; ++k) {
                const int o = i % 2;
                const double fx = std::floor(cx + radii[i] * R * A.c[o][k]), fy = std::floor(cy + radii[i] * R * A.s[o][k]);
                if (fx < 0 || fy < 0 || fx >= gray.cols || fy >= gray.rows) continue;
                const int x = static_cast<int>(fx), y = static_cast<int>(fy);
                const double g = gray.at<uint8_t>(y, x);
                ++acc.n;
                acc.sum += g, acc.sq += g * g;
                const int my = y / mask_scale, mx = x / mask_scale;
                acc.ball += !ball_mask.empty() && ball_mask.at<uint8_t>(my, mx) != 0;
                acc.field += !field_mask.empty() && field_mask.at<uint8_t>(my, mx) != 0;
            }
    };
    sample(disc_r, disc);
    sample(ring_r, ring);
    const auto share = [](int k, int n) { return n ? static_cast<double>(k) / n : 0.0; };
    const double dmean = disc.n ? disc.sum / disc.n : 0.0, rmean = ring.n ? ring.sum / ring.n : 0.0;
    const double var = disc.n ? std::max(disc.sq / disc.n - dmean * dmean, 0.0) : 0.0;
    return {std::log(static_cast<double>(std::max(neighbours, 1))),
            share(disc.ball, disc.n),
            share(ring.ball, ring.n),
            share(disc.field, disc.n),
            share(ring.field, ring.n),
            (dmean - rmean) / 255.0,
            std::sqrt(var) / 64.0,
            std::log(static_cast<double>(w.width)),
            cy / gray.rows,
            support};
}

namespace {

// The Hough check's widest window at full resolution; wider ones are checked on every f-th pixel.
constexpr int kHoughWindow = 64;

// Every f-th pixel of every f-th row of a grey image, from (0, 0).
cv::Mat every_nth(const cv::Mat& src, int f) {
    cv::Mat out((src.rows + f - 1) / f, (src.cols + f - 1) / f, CV_8UC1);
    for (int i = 0; i < out.rows; ++i) {
        const uint8_t* s = src.ptr<uint8_t>(i * f);
        uint8_t* d = out.ptr<uint8_t>(i);
        for (int j = 0; j < out.cols; ++j) d[j] = s[j * f];
    }
    return out;
}

}  // namespace

double circle_support(const cv::Mat& patch, double cx, double cy, double r, double param1) {
    if (!(param1 >= 1.0 && param1 <= 1e6)) throw std::invalid_argument("circle_support: param1 must be in [1, 1e6]");
    // cv::Canny's thresholds (floored, as OpenCV does for the L1 magnitude), then a 3x3 dilation
    cv::Mat edges, dx, dy;
    canny_edges(patch, static_cast<int>(std::floor(std::max(param1 / 2.0, 1.0))), static_cast<int>(std::floor(param1)),
                edges, dx, dy);
    morph_binary(edges, edges, cv::Mat::ones(3, 3, CV_8U), true);
    int hits = 0;
    for (int k = 0; k < 64; ++k) {
        const double t = static_cast<double>(k) * (2.0 * M_PI / 64.0);
        const double fx = std::nearbyint(cx + r * std::cos(t)), fy = std::nearbyint(cy + r * std::sin(t));
        if (fx >= 0 && fy >= 0 && fx < patch.cols && fy < patch.rows)
            hits += edges.at<uint8_t>(static_cast<int>(fy), static_cast<int>(fx)) != 0;
    }
    return static_cast<double>(hits) / 64.0;
}

namespace {

/// The score-weighted mean of one ball's windows (``which``: its best first, then the others best
/// first): the corners averaged and rounded half up (so the box stays inside the frame and at least a
/// pixel wide), the circle averaged, the best window's score. The best window as it is when the
/// weights sum to no more than 0. Python's twin: pipeline.detector.mean_window.
BallDetection mean_ball(const std::vector<BallDetection>& dets, const std::vector<size_t>& which) {
    double sw = 0.0, x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0, cx = 0.0, cy = 0.0, r = 0.0;
    for (size_t i : which) {
        const BallDetection& d = dets[i];
        const double s = d.score;
        sw += s, x0 += s * d.x, y0 += s * d.y, x1 += s * (d.x + d.w), y1 += s * (d.y + d.h);
        cx += s * d.cx, cy += s * d.cy, r += s * d.r;
    }
    BallDetection best = dets[which.front()];
    if (!(sw > 0.0) || !std::isfinite(sw)) return best;
    const auto half_up = [&](double v) { return static_cast<int>(std::floor(v / sw + 0.5)); };
    const int bx0 = half_up(x0), by0 = half_up(y0);
    return BallDetection{bx0, by0, half_up(x1) - bx0, half_up(y1) - by0, cx / sw, cy / sw, r / sw, best.score};
}

}  // namespace

std::vector<BallDetection> detect_balls(const cv::Mat& bgr, const Cascade* cascade, const PipelineParams& p,
                                        PipelineDebug* debug) {
    if (bgr.type() != CV_8UC3 || bgr.empty()) throw std::invalid_argument("frame must be a non-empty uint8 (H, W, 3) image");
    if (!p.use_cascade && !p.use_hsv) throw std::invalid_argument("stages must include 'cascade' or 'hsv'");
    if (p.use_cascade && !cascade) throw std::invalid_argument("the cascade stage needs a cascade");
    const CandidateRule& rule = p.candidates;
    if (p.use_hsv && !rule.colour && !rule.not_field) throw std::invalid_argument("the candidate rule must take colour or not-field pixels");
    if (!(rule.density >= 0.0 && rule.density <= 1.0) || !(rule.enlarge >= 1.0 && rule.enlarge <= 8.0) ||
        !(rule.max_windows >= 0.0))
        throw std::invalid_argument("candidate density must be in [0, 1], enlarge in [1, 8] and max_windows >= 0");
    const bool scored = !p.scorer.weights.empty();
    if (scored && p.scorer.weights.size() != static_cast<size_t>(kScoreFeatures))
        throw std::invalid_argument("the scorer needs " + std::to_string(kScoreFeatures) + " weights");
    const int f = p.analysis_scale;
    if (f < 1 || f > std::min(bgr.rows, bgr.cols)) throw std::invalid_argument("analysis_scale must be in [1, min(H, W)]");
    const int H = bgr.rows, W = bgr.cols;
    cv::Mat gray;
    cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
    // colour, field and candidates on the analysis image (the frame itself at f == 1)
    const cv::Mat small = analysis_image(bgr, f);
    FieldMaskParams field_params = p.field_params;
    field_params.margin = (field_params.margin + f - 1) / f;

    // colour masks: the field's for the hull, the not-field rule and the score (when the score weighs
    // the field's share, or its features are asked for); the ball's for the colour rule and the score
    // (one HSV pass when both are needed). A score that gives the field no weight is the same without
    // it: its features there add 0 * share, and 0 * 0 is the same zero.
    const bool field_weighed = scored && (p.scorer.weights[kFieldDisc] != 0.0 || p.scorer.weights[kFieldRing] != 0.0);
    const bool need_field = p.use_hull || (p.use_hsv && rule.not_field) || (p.use_hsv && (field_weighed || (scored && debug)));
    const bool need_ball = p.use_hsv && (rule.colour || scored);
    cv::Mat green, ball, roi;  // roi empty = the whole frame
    if (need_ball && p.colour_lut) {
        colour_lut_mask(small, p.colour_lut, ball);
        if (need_field) hsv_mask(small, p.field, green);
    } else if (need_field && need_ball) {
        hsv_masks(small, p.field, green, p.ball, ball);
    } else if (need_field) {
        hsv_mask(small, p.field, green);
    } else if (need_ball) {
        hsv_mask(small, p.ball, ball);
    }
    if (p.use_hull) {
        cv::Mat hull;
        if (field_hull(green, hull, field_params)) roi = hull;  // a kept region's hull is never empty
    }
    cv::Mat cand = roi;  // empty = no restriction
    if (p.use_hsv) {
        cv::Mat c;  // a new buffer (assigning an expression to `cand` would write into roi's)
        if (rule.colour && rule.not_field)
            cv::bitwise_or(ball, ~green, c);
        else if (rule.colour)
            c = roi.empty() ? ball : ball.clone();  // nothing writes into the ball mask's buffer then
        else
            cv::bitwise_not(green, c);
        if (!roi.empty()) cv::bitwise_and(c, roi, c);
        cand = c;
    }
    const int lo_s = 2 * p.min_radius, hi_s = 2 * p.max_radius;
    std::vector<CandidateBand> bands;
    std::vector<cv::Rect> blobs, raw, windows;
    std::vector<int> neigh;
    if (p.use_cascade) {
        const cv::Size win = cascade->window_size();
        if (p.use_hsv) {
            const BandBudget budget{std::max(win.width / f, 1), p.scale_factor, rule.max_windows / (static_cast<double>(f) * f),
                                    rule.compact};
            const int lo_a = std::max(lo_s / f, 1), hi_a = std::max(lo_a, (hi_s + f - 1) / f);
            bands = candidate_bands(cand, lo_a, hi_a, rule.density, &budget);
            if (f > 1) {  // the analysis image's bands as the frame's
                std::vector<CandidateBand> framed;
                for (CandidateBand& b : bands) {
                    CandidateBand fb;
                    fb.min_size = std::max(lo_s, f * b.min_size);
                    fb.max_size = std::min(hi_s, f * b.max_size + f - 1);
                    if (fb.min_size > fb.max_size) continue;
                    fb.step = f * b.step;
                    fb.cells = b.cells;
                    fb.frame = cv::Size(W, H);
                    fb.mask = b.mask;  // one value per grid cell of the frame (f * b.step pixels)
                    fb.mask_scale = f * b.mask_scale;
                    framed.push_back(std::move(fb));
                }
                bands = std::move(framed);
            }
            for (const CandidateBand& b : bands)
                if (b.cells) scan_band(*cascade, gray, b, p, raw);
        } else if (level_fits(gray.size(), win, p.scale_factor, lo_s, hi_s)) {
            DetectParams dp;
            dp.scale_factor = p.scale_factor;
            dp.min_neighbors = 0;
            dp.min_size = cv::Size(lo_s, 0);
            dp.max_size = cv::Size(hi_s, H);
            dp.num_threads = p.num_threads;
            dp.mask_scale = f;
            raw = cascade->detect_multi_scale(gray, dp, cand);
        }
        // one order for both paths (the engine's raw order depends on how it splits the work)
        std::sort(raw.begin(), raw.end(), [](const cv::Rect& a, const cv::Rect& b) {
            if (a.width != b.width) return a.width < b.width;
            if (a.height != b.height) return a.height < b.height;
            if (a.y != b.y) return a.y < b.y;
            return a.x < b.x;
        });
        raw.erase(std::unique(raw.begin(), raw.end()), raw.end());
        if (p.greedy_groups) {
            std::vector<int> counts;
            const std::vector<cv::Rect> grouped = group_greedy(raw, p.min_neighbors, p.group_eps, counts);
            for (size_t i = 0; i < grouped.size(); ++i) {
                const std::vector<cv::Rect> c = clipped({grouped[i]}, bgr.size());
                if (c.empty()) continue;
                windows.push_back(c[0]);
                neigh.push_back(counts[i]);
            }
        } else {
            if (!raw.empty()) {
                std::vector<cv::Rect> grouped = raw;
                group_rectangles(grouped, p.min_neighbors, p.group_eps);
                windows = clipped(grouped, bgr.size());
            }
            neigh = similar_counts(windows, raw, p.group_eps);
        }
    } else {
        blobs = blobs_of(cand, (p.min_blob_area + f * f - 1) / (f * f));
        for (cv::Rect& b : blobs) b = cv::Rect(b.x * f, b.y * f, b.width * f, b.height * f);
        std::vector<cv::Rect> sq;
        for (const cv::Rect& b : blobs) {
            const int s = std::max(b.width, b.height);
            sq.emplace_back(b.x + b.width / 2 - s / 2, b.y + b.height / 2 - s / 2, s, s);
        }
        windows = clipped(sq, bgr.size());
        neigh.assign(windows.size(), 1);
    }

    std::vector<BallDetection> dets;
    std::vector<std::vector<double>> feats;
    for (size_t i = 0; i < windows.size(); ++i) {
        const cv::Rect& wdw = windows[i];
        const int x = wdw.x, y = wdw.y, w = wdw.width, h = wdw.height;
        double cx = x + w / 2.0, cy = y + h / 2.0, r = w / 2.0, support = 0.0;
        if (p.use_hough) {
            const int m = std::max(w / 4, 1);
            const int px = std::max(x - m, 0), py = std::max(y - m, 0);
            const cv::Mat full = gray(cv::Rect(px, py, std::min(x + w + m, W) - px, std::min(y + h + m, H) - py));
            // windows wider than kHoughWindow are checked on every fd-th pixel of their patch (the
            // vote grows with the patch's area times its radii: a 320-pixel window took a second)
            const int fd = (w + kHoughWindow - 1) / kHoughWindow, ws = w / fd;
            const cv::Mat patch = fd == 1 ? full : every_nth(full, fd);
            const int side = std::max(patch.rows, patch.cols);
            const std::vector<cv::Vec3f> circles = hough_circles(patch, 1.0, static_cast<double>(side), p.hough_param1,
                                                                 p.hough_param2, std::max(ws / 4, 1), std::max(3 * ws / 4, 2));
            bool found = false;
            for (const cv::Vec3f& c : circles) {
                const double fx = px + static_cast<double>(c[0]) * fd, fy = py + static_cast<double>(c[1]) * fd;
                if (x <= fx && fx < x + w && y <= fy && fy < y + h) {
                    support = circle_support(patch, c[0], c[1], c[2], p.hough_param1);
                    cx = fx, cy = fy, r = static_cast<double>(c[2]) * fd;
                    found = true;
                    break;
                }
            }
            if (!found) continue;
        }
        const int n = neigh[i];
        double score;
        if (scored) {
            std::vector<double> sf = score_features(wdw, n, support, gray, ball, green, f);
            double z = p.scorer.bias;
            for (int k = 0; k < kScoreFeatures; ++k) z += p.scorer.weights[static_cast<size_t>(k)] * sf[static_cast<size_t>(k)];
            score = 1.0 / (1.0 + std::exp(-z));
            if (debug) feats.push_back(std::move(sf));
        } else {
            score = p.use_hough ? n * (1.0 + support) : n;
            if (debug) feats.push_back(score_features(wdw, n, support, gray, ball, green, f));
        }
        dets.push_back(BallDetection{x, y, w, h, cx, cy, r, score});
    }
    std::vector<size_t> order(dets.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        if (dets[a].score != dets[b].score) return dets[a].score > dets[b].score;
        if (dets[a].y != dets[b].y) return dets[a].y < dets[b].y;
        return dets[a].x < dets[b].x;
    });
    std::vector<BallDetection> out;
    std::vector<std::vector<double>> out_feats;
    const auto iou = [](const BallDetection& a, const BallDetection& b) {
        const double ix = std::max(0, std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x));
        const double iy = std::max(0, std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y));
        const double inter = ix * iy;
        return inter / (static_cast<double>(a.w) * a.h + static_cast<double>(b.w) * b.h - inter);
    };
    // whether the centre of b's window lies inside a's (in half pixels, so that it stays exact)
    const auto holds_centre = [](const BallDetection& a, const BallDetection& b) {
        const int cx2 = 2 * b.x + b.w, cy2 = 2 * b.y + b.h;
        return 2 * a.x <= cx2 && cx2 < 2 * (a.x + a.w) && 2 * a.y <= cy2 && cy2 < 2 * (a.y + a.h);
    };
    // one ball, one detection: windows that overlap this much, or of which one holds the other's
    // centre (a window on part of a ball, or one around it with its surroundings), are one ball
    const auto same_ball = [&](const BallDetection& a, const BallDetection& b) {
        return iou(a, b) >= p.nms_iou || holds_centre(a, b) || holds_centre(b, a);
    };
    std::vector<size_t> kept;
    for (size_t i : order) {
        if (dets[i].score < p.min_score) continue;
        if (p.max_balls > 0 && static_cast<int>(out.size()) >= p.max_balls) break;
        if (p.greedy_groups && p.one_per_ball) {
            bool covered = false;
            for (const BallDetection& o : out) covered = covered || same_ball(o, dets[i]);
            if (covered) continue;
        }
        out.push_back(dets[i]);
        kept.push_back(i);
        if (debug) out_feats.push_back(feats[i]);
    }
    if (p.greedy_groups && p.one_per_ball && p.mean_box && !out.empty()) {
        // every other window (whatever its score) joins the first ball kept that it is the same ball as
        std::vector<std::vector<size_t>> members(out.size());
        std::vector<bool> is_kept(dets.size(), false);
        for (size_t k = 0; k < kept.size(); ++k) members[k].push_back(kept[k]), is_kept[kept[k]] = true;
        for (size_t i : order) {
            if (is_kept[i]) continue;
            for (size_t k = 0; k < out.size(); ++k)
                if (same_ball(out[k], dets[i])) {
                    members[k].push_back(i);
                    break;
                }
        }
        for (size_t k = 0; k < out.size(); ++k)
            if (members[k].size() > 1) out[k] = mean_ball(dets, members[k]);  // one window: itself, exactly
    }
    if (debug) {  // the masks at the frame's size
        debug->ball_mask = upsampled(ball, f, H, W);
        debug->field_mask = upsampled(green, f, H, W);
        debug->roi_is_full = roi.empty();
        debug->roi = upsampled(roi, f, H, W);
        cv::Mat shown = upsampled(cand, f, H, W);
        if (p.use_cascade && p.use_hsv) {
            shown = cv::Mat(H, W, CV_8UC1, cv::Scalar(0));
            for (CandidateBand& b : bands) {  // the bands at the frame's size
                b.mask = band_frame_mask(b);
                b.mask_scale = 1;
                shown |= b.mask;
            }
        }
        debug->candidates_is_full = shown.empty();
        debug->candidates = shown;
        debug->bands = std::move(bands);
        debug->blobs = blobs;
        debug->raw_windows = raw;
        debug->windows = windows;
        debug->features = std::move(out_feats);
    }
    return out;
}

}  // namespace ahcc
