#pragma once
/// @file plan.hpp
/// A Detector's whole configuration as one text file (a "plan", written by
/// `ahcc_native.pipeline.plan.write_plan` from a Python Detector), and the per-frame choices that the
/// Python Detector makes around detect_balls (ball colour, field colour, analysis scale), so that a
/// program without Python, the C++ ROS node, runs exactly the detector that wrote the plan.
///
/// Format: the first line is `ahcc-plan 1`; then one `key value...` per line, `#` starts a comment
/// line. Every key appears exactly once (the list is in plan.cpp, `kKeys`); arrays are written as
/// `key count v0 v1 ...`. Numbers are read locale-independently (std::from_chars), so a float
/// written as Python's repr of a float32 or a double comes back exactly.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "ahcc/engine/cascade.hpp"
#include "ahcc/pipeline/pipeline.hpp"

namespace ahcc {

/// How the ball colour is chosen for each frame (when the plan has no colour table).
enum class BallChoice { fixed, automatic };

/// A parsed plan. `params` holds everything detect_balls takes except what is chosen per frame:
/// the ball range (`ball`, or `indoor` / `outdoor` by the frame's median V against `switch_v`), the
/// field range (`field`, its lowest hue following the turf down to `field_hue_floor`), the colour
/// table pointer and the analysis scale (`analysis_scale`, 0: analysis_scale_for the frame's size);
/// `border` black pixels around the frame let windows reach past its edge (boxes clipped back).
struct Plan {
    std::string name;
    bool has_cascade = false;
    CascadeData cascade;
    PipelineParams params;
    BallChoice ball_choice = BallChoice::fixed;
    HsvRange ball{}, indoor{}, outdoor{};
    int switch_v = 160;
    std::vector<uint8_t> colour_lut;  ///< empty, or kColourLutSize cells
    HsvRange field{};
    int field_hue_floor = 0;
    int analysis_scale = 0;
    int border = 0;  ///< black pixels around the frame (Detector's border; 0: none)
};

/// @brief Parse a plan's text; `source` names it in errors.
/// @throws std::runtime_error "SOURCE:LINE: what" for a malformed line, an unknown, repeated or
///         missing key, or a value out of range.
Plan parse_plan(const std::string& text, const std::string& source);

/// @brief parse_plan of a file's contents. @throws std::runtime_error when it cannot be read.
Plan read_plan(const std::string& path);

/// The Python Detector's default analysis scale (pipeline/detector.py, analysis_scale_for): the
/// integer nearest to sqrt(H W / (640 x 480)) (halves up), at least 1, at most min(H, W); with
/// min_size > 0 (2 min_radius) a scale above 1 is raised until the smallest candidate band's grid is
/// no finer in frame pixels than at full resolution.
int analysis_scale_for(int height, int width, int min_size = 0);

/// detect_balls with a plan's per-frame choices, as the Python Detector that wrote the plan makes them.
class PlanDetector {
public:
    /// @throws std::invalid_argument when the plan's cascade is invalid (Cascade's checks).
    explicit PlanDetector(Plan plan);
    ~PlanDetector();
    PlanDetector(const PlanDetector&) = delete;
    PlanDetector& operator=(const PlanDetector&) = delete;

    /// @throws std::invalid_argument for a frame that is not a non-empty CV_8UC3 image.
    std::vector<BallDetection> detect(const cv::Mat& bgr) const;
    /// The field range for this frame (Detector.field_profile).
    HsvRange field_for(const cv::Mat& bgr) const;
    const Plan& plan() const { return plan_; }
    void set_num_threads(int n);

private:
    Plan plan_;
    std::unique_ptr<Cascade> cascade_;
};

}  // namespace ahcc
