#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <random>

#include "core/mesh/shapes.h"
#include "core/metrics/boundary_intersections.h"
#include "core/metrics/distortion.h"
#include "core/param/disk_geometry.h"
#include "core/param/stage_result.h"

using namespace bfree;

namespace {
RowMatrix2d planar_uv(const Mesh& m, const Eigen::Matrix2d& A) { return m.V.leftCols<2>() * A.transpose(); }
}  // namespace

TEST(Metrics, IdentityAndUniformScaleAreUndistorted) {
    const Mesh m = disk(3, 10);
    for (double scale : {1.0, 7.5}) {
        const DistortionSummary s = distortion_summary(m.V, m.F, planar_uv(m, scale * Eigen::Matrix2d::Identity()), m.F);
        EXPECT_EQ(s.flipped, 0);
        EXPECT_NEAR(s.qc_mean, 1.0, 1e-12);
        EXPECT_NEAR(s.qc_max, 1.0, 1e-12);
        EXPECT_NEAR(s.area_log_abs_mean, 0.0, 1e-12);
        EXPECT_NEAR(s.angle_err_mean_deg, 0.0, 1e-9);
        EXPECT_NEAR(s.sym_dirichlet, 1.0, 1e-12);
        EXPECT_EQ(s.boundary_self_intersections, 0);
    }
}

TEST(Metrics, ShearHasItsSingularValueRatio) {
    const Mesh m = grid(4, 4);
    Eigen::Matrix2d A;
    A << 1.0, 0.5, 0.0, 1.0;
    const FaceDistortion d = face_distortion(m.V, m.F, planar_uv(m, A), m.F);
    const Eigen::Vector2d sv = A.jacobiSvd().singularValues();
    for (int f = 0; f < m.num_faces(); ++f) {
        EXPECT_NEAR(d.qc(f), sv(0) / sv(1), 1e-12);
        EXPECT_NEAR(d.log_area(f), 0.0, 1e-12);  // det 1 everywhere
    }
    const DistortionSummary s = summarize(d, 0);
    EXPECT_NEAR(s.qc_p95, sv(0) / sv(1), 1e-12);
    EXPECT_GT(s.angle_err_mean_deg, 1.0);
}

// Every summary value is scale-free, also where the coordinates' products of four leave the
// double range (a mesh at 1e80 had qc_mean null and angle error 22 degrees instead of its own).
TEST(Metrics, FarOutScalesGiveTheSameSummary) {
    Mesh m = grid(6, 5);
    for (int v = 0; v < m.num_vertices(); ++v) m.V(v, 2) = 0.3 * std::sin(m.V(v, 0) * 2.0) * m.V(v, 1);  // curved
    Eigen::Matrix2d A;
    A << 1.0, 0.4, -0.2, 0.8;
    const RowMatrix2d UV = planar_uv(m, A);
    const DistortionSummary unit = distortion_summary(m.V, m.F, UV, m.F);
    ASSERT_GT(unit.angle_err_mean_deg, 1.0);
    for (const auto& [sv, su] : std::vector<std::pair<double, double>>{{1e80, 1e80}, {1e-140, 1e-140}, {1e-300, 1e-300}, {1e80, 1.0}, {1.0, 1e-150}, {1.0, 1e300}, {1.0, 1e-300}}) {
        const RowMatrix3d V = m.V * sv;
        const DistortionSummary s = distortion_summary(V, m.F, UV * su, m.F);
        EXPECT_EQ(s.degenerate, 0) << sv << " " << su;
        EXPECT_NEAR(s.qc_mean, unit.qc_mean, 1e-9 * unit.qc_mean) << sv << " " << su;
        EXPECT_NEAR(s.qc_max, unit.qc_max, 1e-9 * unit.qc_max);
        EXPECT_NEAR(s.area_log_abs_mean, unit.area_log_abs_mean, 1e-9);
        EXPECT_NEAR(s.angle_err_mean_deg, unit.angle_err_mean_deg, 1e-7);
        EXPECT_NEAR(s.sym_dirichlet, unit.sym_dirichlet, 1e-9 * unit.sym_dirichlet);
    }
    // One far vertex that no face uses changes nothing (the extent alone had scaled the rest to
    // nothing: every face "degenerate").
    RowMatrix3d V(m.num_vertices() + 1, 3);
    V << m.V, Eigen::RowVector3d(1e100, 0, 0);
    RowMatrix2d UV2(UV.rows() + 1, 2);
    UV2 << UV, Eigen::RowVector2d(0, 1e200);
    const DistortionSummary far = distortion_summary(V, m.F, UV2, m.F);
    EXPECT_EQ(far.degenerate, 0);
    EXPECT_EQ(far.qc_mean, unit.qc_mean);
    EXPECT_EQ(far.angle_err_mean_deg, unit.angle_err_mean_deg);
}

TEST(Metrics, ReflectedFaceIsFlippedAndMirroredMapIsNot) {
    // Per-face UV indexing, so one face can be reflected on its own.
    const Mesh m = grid(3, 3);
    RowMatrix2d UV(3 * m.num_faces(), 2);
    RowMatrix3i FUV(m.num_faces(), 3);
    for (int f = 0; f < m.num_faces(); ++f)
        for (int a = 0; a < 3; ++a) {
            UV.row(3 * f + a) = m.V.row(m.F(f, a)).head<2>();
            if (f == 4) UV(3 * f + a, 0) = 2.0 - UV(3 * f + a, 0);
            FUV(f, a) = 3 * f + a;
        }
    const FaceDistortion d = face_distortion(m.V, m.F, UV, FUV);
    EXPECT_EQ(summarize(d, 0).flipped, 1);
    EXPECT_TRUE(d.flipped[4]);
    Eigen::Matrix2d mirror;
    mirror << -1, 0, 0, 1;
    const FaceDistortion all = face_distortion(m.V, m.F, planar_uv(m, mirror), m.F);
    EXPECT_EQ(all.majority_sign, -1);
    EXPECT_EQ(summarize(all, 0).flipped, 0);
}

// The repair's checks skip the corner angles; everything else must be what the full pass gives,
// a fold and a collapsed face included.
TEST(Metrics, WithoutAnglesTheRestIsTheSame) {
    const Mesh m = grid(5, 5);
    RowMatrix2d UV = m.V.leftCols<2>();
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> jitter(-0.15, 0.15);
    for (int v = 0; v < UV.rows(); ++v) UV.row(v) += Eigen::RowVector2d(jitter(rng), jitter(rng));
    UV.row(m.F(7, 0)) = UV.row(m.F(7, 1));                                   // a degenerate face
    UV.row(m.F(20, 2)) = 2.0 * UV.row(m.F(20, 0)) - UV.row(m.F(20, 2));      // a fold
    // A sliver whose area is not zero but under 1e-12 of its longest edge squared: degenerate
    // only if the longest edge is measured in the quick pass too.
    const Eigen::RowVector2d p0 = UV.row(m.F(33, 0)), p1 = UV.row(m.F(33, 1));
    const Eigen::RowVector2d normal = Eigen::RowVector2d(p0.y() - p1.y(), p1.x() - p0.x()).normalized();
    UV.row(m.F(33, 2)) = 0.5 * (p0 + p1) + 1e-15 * normal;
    const FaceDistortion all = face_distortion(m.V, m.F, UV, m.F);
    const FaceDistortion fast = face_distortion(m.V, m.F, UV, m.F, Measure::NoAngles);
    ASSERT_GT(std::count(all.flipped.begin(), all.flipped.end(), 1), 0);
    ASSERT_GT(std::count(all.degenerate.begin(), all.degenerate.end(), 1), 0);
    ASSERT_TRUE(all.degenerate[33]);
    ASSERT_NE(all.area2(33), 0.0);
    EXPECT_EQ(fast.flipped, all.flipped);
    EXPECT_EQ(fast.degenerate, all.degenerate);
    EXPECT_EQ(fast.majority_sign, all.majority_sign);
    for (int f = 0; f < m.num_faces(); ++f) {
        EXPECT_EQ(fast.area2(f), all.area2(f));
        EXPECT_EQ(fast.s1(f), all.s1(f));
        EXPECT_EQ(fast.s2(f), all.s2(f));
        if (all.degenerate[f]) continue;
        EXPECT_EQ(fast.qc(f), all.qc(f));
        EXPECT_EQ(fast.log_area(f), all.log_area(f));
    }
    EXPECT_EQ(fast.angle_err_deg.rows(), 0);
    const DistortionSummary a = summarize(all, 0), b = summarize(fast, 0);
    EXPECT_EQ(b.qc_mean, a.qc_mean);
    EXPECT_EQ(b.area_log_abs_mean, a.area_log_abs_mean);
    EXPECT_EQ(b.flipped, a.flipped);
    EXPECT_EQ(b.degenerate, a.degenerate);
    EXPECT_EQ(b.qc_max, a.qc_max);
    EXPECT_EQ(b.sym_dirichlet, a.sym_dirichlet);
    EXPECT_GT(a.angle_err_mean_deg, 0.0);
    EXPECT_TRUE(std::isnan(b.angle_err_mean_deg));
    EXPECT_TRUE(std::isnan(b.qc_p95));
}

TEST(Metrics, DegenerateFacesAreCountedAndExcluded) {
    const Mesh m = grid(2, 1);
    RowMatrix2d UV = m.V.leftCols<2>();
    UV.row(1) = UV.row(0);  // collapses the faces using vertex 1
    const DistortionSummary s = distortion_summary(m.V, m.F, UV, m.F);
    EXPECT_GE(s.degenerate, 1);
    EXPECT_TRUE(std::isfinite(s.qc_mean));
    EXPECT_TRUE(std::isfinite(s.qc_max));
}

TEST(Metrics, OverlappingBoundaryIsDetectedWithoutFlips) {
    // A strip bent into a spiral-free "C" whose two arms overlap: two grids, the second
    // translated over the first, joined by nothing; their boundaries cross.
    Mesh m = grid(4, 1, 4.0, 1.0);
    RowMatrix2d UV = m.V.leftCols<2>();
    // Fold the right half back over the left, keeping orientation (rotate by 180 degrees about a
    // point and shift up by half a cell: the arm crosses, no triangle flips orientation).
    for (int i = 0; i < m.num_vertices(); ++i)
        if (m.V(i, 0) > 2.5) UV.row(i) << m.V(i, 0) - 2.2, m.V(i, 1) + 0.5;
    const auto crossings = boundary_self_intersections(m.F, UV);
    EXPECT_GT(crossings.size(), 0u);
    EXPECT_EQ(count_boundary_self_intersections(m.F, m.V.leftCols<2>()), 0);
    // The same at any scale (its products of differences had underflowed at 1e-300).
    for (const double s : {1e-300, 1e-150, 1e150, 1e300}) {
        EXPECT_EQ(boundary_self_intersections(m.F, RowMatrix2d(UV * s)), crossings) << s;
        EXPECT_EQ(count_boundary_self_intersections(m.F, RowMatrix2d(m.V.leftCols<2>() * s)), 0) << s;
    }
    // The Pipeline's path, with the loops found once (DiskGeometry), finds the same pairs.
    const DiskGeometry disk(m);
    EXPECT_EQ(diagnose(disk, UV).boundary_crossings, crossings);
    EXPECT_EQ(diagnose(m, UV).boundary_crossings, crossings);
}

TEST(Metrics, WeightedPercentileUsesAreas) {
    Eigen::VectorXd v(4), w(4);
    v << 1, 2, 3, 4;
    w << 10, 1, 1, 1;
    EXPECT_EQ(weighted_percentile(v, w, std::vector<char>(4, 1), 0.5), 1.0);
    EXPECT_EQ(weighted_percentile(v, w, std::vector<char>(4, 1), 0.95), 4.0);
}

// The quickselect must give what a full sort gives, ties and masked entries included.
TEST(Metrics, WeightedPercentileMatchesASortedScan) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 200; ++trial) {
        const int n = 1 + trial * 7 % 300;
        Eigen::VectorXd v(n), w(n);
        std::vector<char> mask(n);
        for (int i = 0; i < n; ++i) {
            v(i) = double(rng() % 40) / 4.0;  // many ties
            w(i) = double(1 + rng() % 16) / 8.0;
            mask[i] = rng() % 5 != 0;
        }
        mask[0] = 1;
        std::vector<int> order;
        double total = 0;
        for (int i = 0; i < n; ++i)
            if (mask[i]) order.push_back(i), total += w(i);
        std::sort(order.begin(), order.end(), [&](int a, int b) { return v(a) < v(b); });
        for (double q : {0.0, 0.05, 0.5, 0.95, 1.0}) {
            double cumulative = 0, expected = v(order.back());
            for (int i : order)
                if ((cumulative += w(i)) >= q * total) {
                    expected = v(i);
                    break;
                }
            EXPECT_EQ(weighted_percentile(v, w, mask, q), expected) << "n " << n << " q " << q;
        }
    }
}

// Two islands of one flat square: the right one mirrored in u, as an atlas of a symmetric asset
// lays its halves. Per island neither is flipped; one island folded over (a face of it turned)
// still shows that one face.
TEST(Metrics, MirroredIslandIsNoFlip) {
    RowMatrix3d V(6, 3);
    V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0, 0, 2, 1, 0;
    RowMatrix3i F(4, 3);
    F << 0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2;
    RowMatrix2d UV(8, 2);  // island A: 0-3 as the 3D square; island B: 4-7, mirrored
    UV << 0, 0, 1, 0, 1, 1, 0, 1, 3, 0, 2, 0, 2, 1, 3, 1;
    RowMatrix3i FUV(4, 3);
    FUV << 0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7;
    const DistortionSummary s = distortion_summary(V, F, UV, FUV);
    EXPECT_EQ(s.flipped, 0);
    EXPECT_NEAR(s.qc_mean, 1.0, 1e-12);
    FaceDistortion d = face_distortion(V, F, UV, FUV);
    EXPECT_EQ(std::count(d.flipped.begin(), d.flipped.end(), 1), 2);  // over the whole map: B
    EXPECT_EQ(orient_per_island(d, F, UV, FUV), 2);
    EXPECT_EQ(std::count(d.flipped.begin(), d.flipped.end(), 1), 0);
    UV.row(7) << 2.2, 0.2;  // B's second face turned over: (4, 6, 7) now runs against (4, 5, 6)
    const DistortionSummary folded = distortion_summary(V, F, UV, FUV);
    EXPECT_EQ(folded.flipped, 1);
}

// Every face with its own texture vertices (as some exporters write them, or a glTF split at
// hard normals): faces whose shared 3D edge has equal UV ends on both sides are one island, so
// a fold among them is still a flip (each face had been an island of its own, and none flipped).
TEST(Metrics, UnsharedTextureVerticesStillMakeOneIsland) {
    RowMatrix3d V(4, 3);
    V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
    RowMatrix3i F(2, 3);
    F << 0, 1, 2, 0, 2, 3;
    RowMatrix2d UV(6, 2);  // face 0: rows 0-2, face 1: rows 3-5, the diagonal's ends equal
    UV << 0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1;
    RowMatrix3i FUV(2, 3);
    FUV << 0, 1, 2, 3, 4, 5;
    FaceDistortion d = face_distortion(V, F, UV, FUV);
    EXPECT_EQ(orient_per_island(d, F, UV, FUV), 1);
    EXPECT_EQ(distortion_summary(V, F, UV, FUV).flipped, 0);
    UV.row(5) << 1, 0;  // face 1 turned over the diagonal: the two faces overlap
    EXPECT_EQ(distortion_summary(V, F, UV, FUV).flipped, 1);
    UV.row(5) << 0.5, 2;  // face 1 on the far side of its own diagonal copy, which is moved too:
    UV.row(4) << 2, 2;    // no UV edge shared any more, so two islands, each as it is
    FaceDistortion apart = face_distortion(V, F, UV, FUV);
    EXPECT_EQ(orient_per_island(apart, F, UV, FUV), 2);
}
