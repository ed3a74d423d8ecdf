// The heatmaps' one colour table and range rule (app/io/colormap.h, heatmap.h), which the viewer's
// panes and every export share.
#include <gtest/gtest.h>

#include "app/io/colormap.h"
#include "app/io/heatmap.h"

using namespace bfree;

namespace {
void expect_rgb(const Eigen::Vector3d& c, const Rgb& want) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], want[k], 1e-6) << k;
}
}  // namespace

TEST(Heatmap, ColoursFollowTheScaleFaultsHaveTheirOwn) {
    FaceDistortion d;
    d.qc = Eigen::VectorXd(4);
    d.qc << 1.0, 3.0, 5.0, 2.0;
    d.log_area = Eigen::VectorXd::Zero(4);
    d.flipped = {0, 0, 1, 0};
    d.degenerate = {0, 0, 0, 1};
    DistortionSummary s;
    s.qc_p95 = 3.0;
    const RowMatrix3d c = face_heat_colors(d, heatmap_scale(Heatmap::Qc, s));
    expect_rgb(c.row(0).transpose(), viridis(0.0f));  // viridis' dark purple at QC 1
    expect_rgb(c.row(1).transpose(), viridis(1.0f));  // its yellow at the p95
    expect_rgb(c.row(2).transpose(), kFlipRgb);
    expect_rgb(c.row(3).transpose(), kDegenerateRgb);
    EXPECT_NEAR(viridis(1.0f)[0], 0.993f, 1e-6);
    EXPECT_NEAR(diverging(0.0f)[2], 0.675f, 1e-6);  // blue where UV shrank
    EXPECT_NEAR(diverging(1.0f)[0], 0.698f, 1e-6);  // red where it grew
}

TEST(Heatmap, PerfectMapsStillHaveARange) {
    DistortionSummary s;
    s.qc_p95 = 1.0;
    s.area_log_abs_p95 = 0.0;
    const HeatmapScale qc = heatmap_scale(Heatmap::Qc, s), area = heatmap_scale(Heatmap::Area, s);
    EXPECT_DOUBLE_EQ(qc.lo, 1.0);
    EXPECT_DOUBLE_EQ(qc.hi, 1.01);
    EXPECT_DOUBLE_EQ(area.lo, -0.01);
    EXPECT_DOUBLE_EQ(area.hi, 0.01);
}
