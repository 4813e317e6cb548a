// The ball tracker (tracker.hpp): ahcc_native.stream.tracker's filter, operation for operation.
#include "ahcc/stream/tracker.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ahcc {

const char* track_state_name(TrackState s) {
    switch (s) {
        case TrackState::tracking: return "tracking";
        case TrackState::coasting: return "coasting";
        case TrackState::lost: return "lost";
    }
    return "lost";
}

namespace {

void check_positive(const char* name, double v) {
    if (!(std::isfinite(v) && v > 0)) throw std::invalid_argument(std::string(name) + " must be a finite number > 0");
}

// Python's x ** 2 on floats is libm's pow: the same call here gives the same bits.
double sq(double x) { return std::pow(x, 2.0); }

}  // namespace

void Tracker::Axis::predict(double dt, double accel_var) {
    const double g0 = dt * dt / 2.0, g1 = dt;
    p += dt * v;
    const double a = ppos, b = pcross, c = pvel;
    ppos = a + dt * b + dt * (b + dt * c) + accel_var * g0 * g0;
    pcross = b + dt * c + accel_var * g0 * g1;
    pvel = c + accel_var * g1 * g1;
}

void Tracker::Axis::correct(double z, double r) {
    const double a = ppos, b = pcross, c = pvel;
    const double s = a + r;
    const double k0 = a / s, k1 = b / s;
    const double innov = z - p;
    p += k0 * innov;
    v += k1 * innov;
    const double m = 1.0 - k0;
    ppos = m * a * m + k0 * r * k0;
    pcross = -m * a * k1 + m * b + k0 * r * k1;
    pvel = k1 * a * k1 - 2.0 * k1 * b + c + k1 * r * k1;
}

Tracker::Tracker(const TrackerParams& params) : p_(params) {
    if (p_.max_coast < 0) throw std::invalid_argument("max_coast must be >= 0");
    check_positive("gate", p_.gate);
    if (p_.max_distance > 0) check_positive("max_distance", p_.max_distance);
    if (p_.radius_ratio > 0 && !(std::isfinite(p_.radius_ratio) && p_.radius_ratio >= 1.0))
        throw std::invalid_argument("radius_ratio must be >= 1 (or <= 0: no radius gate)");
    check_positive("measurement_std", p_.measurement_std);
    check_positive("accel_std", p_.accel_std);
    check_positive("init_velocity_std", p_.init_velocity_std);
    check_positive("radius_alpha", p_.radius_alpha);
    if (p_.radius_alpha > 1.0) throw std::invalid_argument("radius_alpha must be in (0, 1]");
    R_ = sq(p_.measurement_std);
    reset();
}

void Tracker::reset() {
    active_ = false;
    r_ = 0;
    hits_ = misses_ = frame_ = 0;
    last_ = TrackOut{};
}

void Tracker::start(const BallDetection& d) {
    const double pv = sq(p_.measurement_std), vv = sq(p_.init_velocity_std);
    ax_ = Axis{d.cx, 0.0, pv, 0.0, vv};
    ay_ = Axis{d.cy, 0.0, pv, 0.0, vv};
    active_ = true;
    r_ = d.r;
    hits_ = 1;
    misses_ = 0;
}

bool Tracker::gated(const BallDetection& d) const {
    if (!active_) return true;
    const double ix = d.cx - ax_.p, iy = d.cy - ay_.p;
    const double d2 = ix * ix / (ax_.ppos + R_) + iy * iy / (ay_.ppos + R_);
    if (d2 > p_.gate) return false;
    if (p_.max_distance > 0 && std::hypot(ix, iy) > p_.max_distance) return false;
    if (p_.radius_ratio > 0 && r_ > 0) {
        const double q = d.r / r_;
        if (!(1.0 / p_.radius_ratio <= q && q <= p_.radius_ratio)) return false;
    }
    return true;
}

void Tracker::correct(const BallDetection& d) {
    ax_.correct(d.cx, R_);
    ay_.correct(d.cy, R_);
    r_ += p_.radius_alpha * (d.r - r_);
    ++hits_;
    misses_ = 0;
}

TrackOut Tracker::update(const std::vector<BallDetection>& dets, double dt) {
    check_positive("dt", dt);
    for (size_t i = 0; i < dets.size(); ++i) {
        const BallDetection& d = dets[i];
        if (!(std::isfinite(d.cx) && std::isfinite(d.cy) && std::isfinite(d.r)) || d.r < 0)
            throw std::invalid_argument("detections[" + std::to_string(i) + "] must have a finite centre and a radius >= 0");
    }
    ++frame_;
    int matched = -1;
    if (!active_) {
        if (!dets.empty()) {
            start(dets[0]);
            matched = 0;
        }
    } else {
        const double q = sq(p_.accel_std);
        ax_.predict(dt, q);
        ay_.predict(dt, q);
        for (size_t i = 0; i < dets.size(); ++i) {
            if (gated(dets[i])) {
                correct(dets[i]);
                matched = static_cast<int>(i);
                break;
            }
        }
        if (matched < 0) {
            ++misses_;
            if (misses_ > p_.max_coast) {
                active_ = false;
                // a detection that failed the gates of the track just dropped starts the next one
                if (!dets.empty()) {
                    start(dets[0]);
                    matched = 0;
                }
            }
        }
    }
    TrackOut out;
    out.frame = frame_;
    if (!active_) {
        out.state = TrackState::lost;
        out.misses = misses_;
        misses_ = 0;
    } else {
        out.state = matched >= 0 ? TrackState::tracking : TrackState::coasting;
        out.x = ax_.p, out.y = ay_.p, out.vx = ax_.v, out.vy = ay_.v, out.r = r_;
        out.matched = matched;
        out.hits = hits_;
        out.misses = misses_;
    }
    last_ = out;
    return out;
}

}  // namespace ahcc
