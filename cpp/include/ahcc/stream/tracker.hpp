#pragma once
/// @file tracker.hpp
/// The single-ball constant-velocity Kalman tracker of `ahcc_native.stream.tracker` (its docstring
/// states the model and the gates), for the C++ ROS node: the same arithmetic in the same order, so
/// that both give the same track for the same detections.
#include <vector>

#include "ahcc/pipeline/pipeline.hpp"

namespace ahcc {

struct TrackerParams {
    int max_coast = 5;
    double gate = 9.21;
    double max_distance = 0.0;   ///< <= 0: no distance gate (Python's None)
    double radius_ratio = 2.0;   ///< <= 0: no radius gate (Python's None)
    double measurement_std = 2.0;
    double accel_std = 1.5;
    double init_velocity_std = 15.0;
    double radius_alpha = 0.3;
};

enum class TrackState { tracking, coasting, lost };

/// One frame's track; x, y, vx, vy, r are meaningful unless `state` is lost; `matched` is -1 for none.
struct TrackOut {
    TrackState state = TrackState::lost;
    double x = 0, y = 0, vx = 0, vy = 0, r = 0;
    int matched = -1;
    int hits = 0, misses = 0, frame = 0;
};

const char* track_state_name(TrackState s);

class Tracker {
public:
    /// @throws std::invalid_argument for a parameter outside the Python Tracker's ranges.
    explicit Tracker(const TrackerParams& params = {});
    /// Advance by dt frames (> 0) and use the first detection (best first) that passes the gates.
    /// @throws std::invalid_argument for dt <= 0 or a detection with a non-finite centre or radius < 0.
    TrackOut update(const std::vector<BallDetection>& dets, double dt = 1.0);
    void reset();
    const TrackOut& track() const { return last_; }

private:
    struct Axis {
        double p = 0, v = 0, ppos = 0, pcross = 0, pvel = 0;
        void predict(double dt, double accel_var);
        void correct(double z, double r);
    };
    bool gated(const BallDetection& d) const;
    void start(const BallDetection& d);
    void correct(const BallDetection& d);

    TrackerParams p_;
    double R_;
    bool active_ = false;
    Axis ax_, ay_;
    double r_ = 0;
    int hits_ = 0, misses_ = 0, frame_ = 0;
    TrackOut last_;
};

}  // namespace ahcc
