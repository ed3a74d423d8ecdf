#pragma once
// Distortion of a UV map, exactly as ../shared/METRICS.md defines it: per face, per corner and
// summarized. Independent of vertex order and of the map's global scale, rotation, translation.
#include <vector>

#include "core/mesh/mesh.h"

namespace bfree {

// What face_distortion measures: everything, or all but the corner angles (angle_ratio and
// angle_err_deg then stay empty), whose atan2 calls are most of its cost: a quick check, whose
// summary has the means and counts only. The repair checks many candidate maps and needs only
// flips, degeneracy and mean qc and area of them.
enum class Measure { All, NoAngles };

struct FaceDistortion {
    Eigen::VectorXd area3;      // #F 3D area
    Eigen::VectorXd area2;      // #F signed UV area
    Eigen::VectorXd s1, s2;     // #F singular values of J (flat 3D triangle -> UV), s1 >= s2
    Eigen::VectorXd qc;         // #F s1 / s2 (infinite when degenerate)
    Eigen::VectorXd log_area;   // #F log of normalized UV area over normalized 3D area
    RowMatrix3d angle_ratio;    // #F by 3 UV angle / 3D angle per corner
    RowMatrix3d angle_err_deg;  // #F by 3 |UV angle - 3D angle| in degrees
    std::vector<char> flipped;     // #F opposite to the majority orientation (not degenerate)
    std::vector<char> degenerate;  // #F |2 A2| <= 1e-12 (longest UV edge)^2, or non-finite UV
    int majority_sign = 1;         // +1: counter-clockwise carries more 3D area
    Measure measure = Measure::All;  // NoAngles: angle_ratio and angle_err_deg are empty
};

// V #V by 3, F #F by 3, UV #U by 2, FUV #F by 3 (indices into UV; F itself when UV is per vertex).
// V or UV whose typical edge is beyond 1e+-40 is first scaled by a power of two to about unit
// size (so their areas and s1, s2 are then in those units; everything else is scale-free).
FaceDistortion face_distortion(const RowMatrix3d& V, const RowMatrix3i& F, const RowMatrix2d& UV,
                               const RowMatrix3i& FUV, Measure measure = Measure::All);

struct DistortionSummary {
    int faces = 0, flipped = 0, degenerate = 0;
    double qc_mean = 0, qc_p95 = 0, qc_max = 0;
    double area_log_abs_mean = 0, area_log_abs_p95 = 0;
    double angle_err_mean_deg = 0;
    double sym_dirichlet = 0;
    int boundary_self_intersections = 0;
};

// METRICS.md summary: 3D-area-weighted means and percentiles (weighted p95 = smallest value
// whose cumulative weight reaches 95%), degenerate faces excluded from QC/area/Dirichlet.
// From a quick check (Measure::NoAngles, no angles in d) the p95s and angle_err_mean_deg are NaN.
DistortionSummary summarize(const FaceDistortion& d, int boundary_self_intersections);

// A file's texture atlas may hold several UV islands (faces joined through a shared UV vertex of
// FUV, or across a 3D edge of F whose ends have equal UV values on both sides; UV #UV by 2), and
// mirror whole ones (symmetric assets: cube_mirror.obj's three mirrored faces' islands had been
// 384 "flipped" faces at QC 1.000): flips are judged against each island's own majority
// orientation (METRICS.md's rule, per island: an atlas is one map per island). One island:
// unchanged. Returns the number of islands.
int orient_per_island(FaceDistortion& d, const RowMatrix3i& F, const RowMatrix2d& UV, const RowMatrix3i& FUV);

// Everything at once for a map with its own UV indexing, its flips judged per island.
DistortionSummary distortion_summary(const RowMatrix3d& V, const RowMatrix3i& F, const RowMatrix2d& UV,
                                     const RowMatrix3i& FUV);

// Area-weighted percentile of `values` (q in [0,1]) over entries with mask = 1.
double weighted_percentile(const Eigen::VectorXd& values, const Eigen::VectorXd& weights,
                           const std::vector<char>& mask, double q);

}  // namespace bfree
