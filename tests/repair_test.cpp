// Beyond the paper (issue 7): refinement, boundary spacing, foldover and overlap repair.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <thread>

#include <Eigen/Eigenvalues>

#include "core/cut/auto_cut.h"
#include "core/cut/cut_io.h"
#include "core/cut/cut_mesh.h"
#include "core/error.h"
#include "core/mesh/mesh_io.h"
#include "core/mesh/shapes.h"
#include "core/mesh/validate.h"
#include "core/metrics/boundary_intersections.h"
#include "core/ops/tensors.h"
#include "core/param/boundary.h"
#include "core/param/circle_conformal.h"
#include "core/param/free_conformal.h"
#include "core/param/refine.h"
#include "core/pipeline/pipeline.h"
#include "core/repair/boundary_contact.h"
#include "core/repair/embedding.h"
#include "core/repair/repair.h"
#include "core/repair/scaffold.h"
#include "core/repair/straighten_curls.h"
#include "core/repair/untangle.h"
#include "tests/test_util.h"

using namespace bfree;

namespace {

RowMatrix2d planar_uv(const Mesh& m) { return m.V.leftCols(2); }

// Grid vertex (i, j) of grid(n, n).
int grid_vertex(int n, int i, int j) { return j * (n + 1) + i; }

// A strip [0, 2 pi * 1.15] x [1, 1.3] wound around the origin: the planar map of a flat
// rectangle whose two ends overlap by 15% of a turn, with no flipped triangle.
struct WoundStrip {
    Mesh mesh;
    RowMatrix2d UV;
};
WoundStrip wound_strip() {
    WoundStrip s;
    s.mesh = grid(120, 3, 2.0 * M_PI * 1.15, 0.3);
    s.UV.resize(s.mesh.num_vertices(), 2);
    for (int v = 0; v < s.mesh.num_vertices(); ++v) {
        const double t = s.mesh.V(v, 0), r = 1.0 + s.mesh.V(v, 1);
        s.UV.row(v) << r * std::cos(t), -r * std::sin(t);  // clockwise keeps the strip counter-clockwise
    }
    return s;
}

// A valid texture layout: nothing flipped, degenerate or overlapping.
void expect_valid(const StageResult& r) {
    EXPECT_EQ(r.metrics.flipped, 0);
    EXPECT_EQ(r.metrics.degenerate, 0);
    EXPECT_EQ(r.metrics.boundary_self_intersections, 0);
}

}  // namespace

TEST(Untangle, AnalyticHessianMatchesFiniteDifferences) {
    const Eigen::Matrix2d cases[] = {(Eigen::Matrix2d() << 1.3, 0.2, -0.4, 0.7).finished(),
                                     (Eigen::Matrix2d() << 0.1, 2.0, 1.5, -0.3).finished(),  // inverted
                                     (Eigen::Matrix2d() << 1.0, 0.0, 0.0, 1.0).finished(),
                                     (Eigen::Matrix2d() << 0.0, 1e-3, -2.0, 0.5).finished(),
                                     (Eigen::Matrix2d() << 0.0, 0.0, 0.0, 0.0).finished(),  // collapsed
                                     (Eigen::Matrix2d() << 0.6, -0.8, 0.8, 0.6).finished(),  // a rotation
                                     (Eigen::Matrix2d() << 0.6, 0.8, 0.8, -0.6).finished()};  // a reflection
    for (const double eps : {1e-1, 1e-3}) {
        for (const Eigen::Matrix2d& J : cases) {
            Eigen::Matrix4d fd;
            const double h = 1e-6;
            for (int e = 0; e < 4; ++e) {
                Eigen::Matrix2d Jp = J, Jm = J, gp, gm;
                Jp(e / 2, e % 2) += h;
                Jm(e / 2, e % 2) -= h;
                untangle_density(Jp, 1.0, eps, &gp);
                untangle_density(Jm, 1.0, eps, &gm);
                for (int r = 0; r < 4; ++r) fd(r, e) = (gp(r / 2, r % 2) - gm(r / 2, r % 2)) / (2 * h);
            }
            const Eigen::Matrix4d H = untangle_density_hessian(J, 1.0, eps, false);
            EXPECT_LT((H - fd).norm(), 1e-5 * std::max(1.0, fd.norm())) << J << "\neps " << eps;
            // The projection is the nearest positive semi-definite matrix: H's eigenvalues clamped at 0.
            const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(H);
            const Eigen::Matrix4d clamped =
                es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).asDiagonal() * es.eigenvectors().transpose();
            const Eigen::Matrix4d P = untangle_density_hessian(J, 1.0, eps, true);
            EXPECT_LT((P - clamped).norm(), 1e-9 * std::max(1.0, H.norm())) << J << "\neps " << eps;
        }
    }
}

namespace {

// The n-by-n grid as an untangling problem: each triangle's reference is its own flat shape,
// the interior free, the border fixed. So the minimum is the flat grid itself.
UntangleProblem grid_problem(const Mesh& g, int n) {
    UntangleProblem p;
    p.F = g.F;
    const RowMatrix2d flat = planar_uv(g);
    for (int f = 0; f < g.num_faces(); ++f) {
        Eigen::Matrix2d E;
        E.col(0) = (flat.row(g.F(f, 1)) - flat.row(g.F(f, 0))).transpose();
        E.col(1) = (flat.row(g.F(f, 2)) - flat.row(g.F(f, 0))).transpose();
        p.ref_inverse.push_back(E.inverse());
    }
    p.weight = Eigen::VectorXd::Constant(g.num_faces(), 1.0);
    p.free.assign(g.num_vertices(), 0);
    for (int i = 1; i < n; ++i)
        for (int j = 1; j < n; ++j) p.free[grid_vertex(n, i, j)] = 1;
    return p;
}

}  // namespace

// A grid whose fixed border is mirrored can never be untangled. With a bound on the inverted
// count the untangler gives up after hopeless_after eps updates and says so; without one it
// goes on until the count stalls.
TEST(Untangle, HopelessRegionIsGivenUpEarly) {
    const Mesh g = grid(6, 6);
    const UntangleProblem p = grid_problem(g, 6);
    RowMatrix2d start = planar_uv(g);
    start.col(0) *= -1.0;
    UntangleParams bounded;
    bounded.hopeless_after = 2;
    bounded.hopeless_inverted = 0;
    RowMatrix2d X = start;
    const UntangleResult r = untangle(p, X, bounded);
    EXPECT_TRUE(r.hopeless);
    EXPECT_FALSE(r.untangled);
    EXPECT_EQ(r.outer_iterations, 2);
    X = start;
    const UntangleResult plain = untangle(p, X, UntangleParams());
    EXPECT_FALSE(plain.hopeless);
    EXPECT_FALSE(plain.untangled);
    EXPECT_GT(plain.outer_iterations, 2);
}

// The grid with its fixed border mirrored, the interior jittered: the untangling cannot succeed,
// and at each eps Newton only creeps back towards the mirrored grid. A run that has settled
// (UntangleParams::quiet_*) ends there instead of taking all its steps; it still fails, as it
// must, with as many triangles inverted, in under half the steps.
TEST(Untangle, SettledRunsEndBeforeTheirSteps) {
    const int n = 6;
    const Mesh g = grid(n, n);
    const UntangleProblem p = grid_problem(g, n);
    RowMatrix2d start = planar_uv(g);
    start.col(0) *= -1.0;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> jitter(-0.3 / n, 0.3 / n);
    for (int v = 0; v < g.num_vertices(); ++v)
        if (p.free[v]) start.row(v) += Eigen::RowVector2d(jitter(rng), jitter(rng));
    UntangleParams full;
    full.quiet_steps = 0;
    RowMatrix2d quick = start, slow = start;
    const UntangleResult q = untangle(p, quick, UntangleParams()), s = untangle(p, slow, full);
    EXPECT_FALSE(q.untangled);
    EXPECT_FALSE(s.untangled);
    const Eigen::VectorXd dq = jacobian_determinants(p, quick), ds = jacobian_determinants(p, slow);
    EXPECT_EQ((dq.array() <= 0).count(), (ds.array() <= 0).count());
    EXPECT_LT(2 * q.inner_iterations, s.inner_iterations) << q.inner_iterations << " against " << s.inner_iterations;
}

// Mean value coordinates have linear precision: a jittered planar grid, its border fixed where
// it is, comes back exactly from any start. (Tutte's uniform weights would not: the jitter is
// 0.3 of the spacing.)
TEST(MeanValueEmbedding, PlanarMeshComesBackUnchanged) {
    const int n = 6;
    Mesh g = grid(n, n);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> jitter(-0.3 / n, 0.3 / n);
    for (int i = 1; i < n; ++i)
        for (int j = 1; j < n; ++j) g.V.row(grid_vertex(n, i, j)) += Eigen::RowVector3d(jitter(rng), jitter(rng), 0.0);
    const UntangleProblem p = grid_problem(g, n);
    RowMatrix2d X = planar_uv(g);
    for (int v = 0; v < g.num_vertices(); ++v)
        if (p.free[v]) X.row(v).setZero();
    ASSERT_TRUE(mean_value_embedding(p, p.free, X));
    EXPECT_LT((X - planar_uv(g)).cwiseAbs().maxCoeff(), 1e-12);
}

// A curved disk (a hemisphere, references its 3D triangles) with its rim on a circle: every
// triangle positive (Floater 2003).
TEST(MeanValueEmbedding, CurvedDiskOnACircleHasNoFolds) {
    const Mesh m = hemisphere(8, 24);
    UntangleProblem p;
    p.F = m.F;
    for (int f = 0; f < m.num_faces(); ++f) {
        const Eigen::Vector3d e1 = m.V.row(m.F(f, 1)) - m.V.row(m.F(f, 0)), e2 = m.V.row(m.F(f, 2)) - m.V.row(m.F(f, 0));
        Eigen::Matrix2d E;
        E << e1.norm(), e1.dot(e2) / e1.norm(), 0.0, e1.cross(e2).norm() / e1.norm();
        p.ref_inverse.push_back(E.inverse());
    }
    p.weight = Eigen::VectorXd::Ones(m.num_faces());
    p.free.assign(m.num_vertices(), 1);
    RowMatrix2d X = RowMatrix2d::Zero(m.num_vertices(), 2);
    for (int v : find_boundary(m).all_vertices()) {
        p.free[v] = 0;
        X.row(v) = m.V.row(v).head<2>().normalized();
    }
    ASSERT_TRUE(mean_value_embedding(p, p.free, X));
    EXPECT_GT(jacobian_determinants(p, X).minCoeff(), 0.0);
    EXPECT_GT(X.col(0).maxCoeff() - X.col(0).minCoeff(), 1.9);
}

// With Eigen's simplicial and with CHOLMOD's supernodal factorization of the Newton systems
// (UntangleParams::cholmod_min_rows 0 takes CHOLMOD for every size).
TEST(Untangle, FoldedGridBecomesPositive) {
    const Mesh g = grid(6, 6);
    const UntangleProblem p = grid_problem(g, 6);
    for (const int cholmod_min_rows : {UntangleParams().cholmod_min_rows, 0}) {
        RowMatrix2d X = planar_uv(g);
        X.row(grid_vertex(6, 3, 3)) << 0.95, 0.9;  // far across its neighbours: a fold
        ASSERT_LT(jacobian_determinants(p, X).minCoeff(), 0.0);
        UntangleParams params;
        params.cholmod_min_rows = cholmod_min_rows;
        const UntangleResult r = untangle(p, X, params);
        EXPECT_TRUE(r.untangled) << cholmod_min_rows;
        EXPECT_GT(jacobian_determinants(p, X).minCoeff(), 0.0) << cholmod_min_rows;
        EXPECT_LT((X - planar_uv(g)).cwiseAbs().maxCoeff(), 1e-4) << cholmod_min_rows;
    }
}

// The per-triangle work on two threads is summed in triangle order: the same bits as on one.
// A grid large enough for the parallel path (over 2,000 active triangles), folded in places.
TEST(Untangle, TwoThreadsGiveTheSameBitsAsOne) {
    const int n = 40;
    const Mesh g = grid(n, n);
    const UntangleProblem p = grid_problem(g, n);
    RowMatrix2d start = planar_uv(g);
    for (int v = 0; v < g.num_vertices(); ++v)
        if (p.free[v]) start.row(v) = start.row(v).array().pow(2.0).matrix();
    start.row(grid_vertex(n, 20, 20)) = start.row(grid_vertex(n, 22, 23));  // folds
    start.row(grid_vertex(n, 7, 30)) = start.row(grid_vertex(n, 9, 28));
    ASSERT_LT(jacobian_determinants(p, start).minCoeff(), 0.0);
    RowMatrix2d one = start, two = start;
    UntangleParams params;
    const UntangleResult r1 = untangle(p, one, params);
    params.threads = 2;
    const UntangleResult r2 = untangle(p, two, params);
    EXPECT_TRUE(r1.untangled);
    EXPECT_EQ(r1.inner_iterations, r2.inner_iterations);
    EXPECT_TRUE((one.array() == two.array()).all()) << (one - two).cwiseAbs().maxCoeff();
}

// Newton steps from an old factor (UntangleParams::stale_steps) must reach the minimum the
// fresh ones reach: a squeezed but valid grid goes back to the flat grid either way, and with
// either factorization.
TEST(Untangle, StepsFromAnOldFactorReachTheSameMinimum) {
    const int n = 12;
    const Mesh g = grid(n, n);
    const UntangleProblem p = grid_problem(g, n);
    const RowMatrix2d flat = planar_uv(g);
    RowMatrix2d start = flat;  // squeezed towards one corner: valid, far from the minimum
    for (int v = 0; v < g.num_vertices(); ++v)
        if (p.free[v]) start.row(v) = start.row(v).array().pow(3.0).matrix();
    ASSERT_GT(jacobian_determinants(p, start).minCoeff(), 0.0);
    for (const int stale : {0, 4})
        for (const int cholmod_min_rows : {UntangleParams().cholmod_min_rows, 0}) {
            RowMatrix2d X = start;
            UntangleParams params;
            params.stale_steps = stale;
            params.cholmod_min_rows = cholmod_min_rows;
            const UntangleResult r = untangle(p, X, params);
            EXPECT_TRUE(r.untangled);
            EXPECT_LT((X - flat).cwiseAbs().maxCoeff(), 1e-6) << "stale_steps " << stale << ", " << cholmod_min_rows;
        }
}

TEST(Repair, KnownFoldIsRepairedLocally) {
    const int n = 16;
    const Mesh g = grid(n, n);
    RowMatrix2d UV = planar_uv(g);
    const int v = grid_vertex(n, 8, 8);
    UV.row(v) += Eigen::RowVector2d(2.5 / n, 1.5 / n);  // over two neighbours: several faces flip
    const StageDiagnostics before = diagnose(g, UV);
    ASSERT_GT(before.flipped_faces.size(), 0u);
    const StageResult r = repair_map(g, UV);
    expect_valid(r);
    // Local: a vertex far from the fold has not moved at all.
    EXPECT_EQ(r.UV.row(grid_vertex(n, 1, 1)), UV.row(grid_vertex(n, 1, 1)));
    EXPECT_EQ(r.UV.row(grid_vertex(n, 15, 2)), UV.row(grid_vertex(n, 15, 2)));
    // And the repaired grid is close to the undisturbed one.
    EXPECT_LT((r.UV - planar_uv(g)).rowwise().norm().maxCoeff(), 1.0 / n);  // back inside its cell
}

TEST(Repair, ValidMapIsReturnedUnchanged) {
    const Mesh h = hemisphere(8, 24);
    Pipeline p(h);
    ASSERT_TRUE(p.run_to(Stage::FixedQH));
    const RowMatrix2d& UV = p.record(Stage::FixedQH).result.UV;
    const StageResult r = repair_map(h, UV);
    EXPECT_EQ(r.UV, UV);  // bit for bit
    EXPECT_EQ(r.metrics.qc_mean, p.record(Stage::FixedQH).result.metrics.qc_mean);
    // Its before/after numbers are the map's own (they had been 0 in the report).
    ASSERT_TRUE(r.repair.has_value());
    EXPECT_EQ(r.repair->faults_before, 0);
    EXPECT_EQ(r.repair->unflipped_before.qc_mean, r.metrics.qc_mean);
    EXPECT_EQ(r.repair->unflipped_after.area_log_abs_mean, r.metrics.area_log_abs_mean);
}

TEST(Repair, MirroredMapKeepsItsOrientation) {
    const int n = 12;
    const Mesh g = grid(n, n);
    RowMatrix2d UV = planar_uv(g);
    UV.col(0) *= -1.0;  // clockwise majority
    UV.row(grid_vertex(n, 6, 6)) += Eigen::RowVector2d(-2.5 / n, 1.5 / n);
    ASSERT_GT(diagnose(g, UV).flipped_faces.size(), 0u);
    const StageResult r = repair_map(g, UV);
    EXPECT_EQ(r.metrics.flipped, 0);
    EXPECT_EQ(face_distortion(g.V, g.F, r.UV, g.F).majority_sign, -1);
}

TEST(Repair, OverlappingBoundaryIsDetectedAndSeparated) {
    const WoundStrip s = wound_strip();
    const StageDiagnostics d = diagnose(s.mesh, s.UV);
    EXPECT_EQ(d.flipped_faces.size(), 0u);
    ASSERT_GT(d.boundary_crossings.size(), 0u);  // the two ends overlap
    const StageResult r = repair_map(s.mesh, s.UV);
    expect_valid(r);
}

TEST(Repair, CollapsedHoleReopens) {
    // A disk with a hole turned inside out in UV (the loop reflected through its centre and
    // shrunk), as a collapsing free hole leaves it: the faces along the hole flip.
    Mesh d = disk(10, 32);
    std::vector<int> keep;
    for (int f = 0; f < d.num_faces(); ++f) {  // a round hole: the faces outside ring 3
        const double inner = std::min({d.V.row(d.F(f, 0)).norm(), d.V.row(d.F(f, 1)).norm(), d.V.row(d.F(f, 2)).norm()});
        if (inner > 0.35) keep.push_back(f);
    }
    Mesh holed;
    holed.V = d.V;
    holed.F.resize(keep.size(), 3);
    for (size_t k = 0; k < keep.size(); ++k) holed.F.row(k) = d.F.row(keep[k]);
    // drop the vertices the hole removed
    std::vector<int> used(holed.num_vertices(), -1);
    int next = 0;
    for (int f = 0; f < holed.num_faces(); ++f)
        for (int c = 0; c < 3; ++c)
            if (used[holed.F(f, c)] < 0) used[holed.F(f, c)] = next++;
    Mesh m;
    m.V.resize(next, 3);
    for (int v = 0; v < holed.num_vertices(); ++v)
        if (used[v] >= 0) m.V.row(used[v]) = holed.V.row(v);
    m.F = holed.F.unaryExpr([&](int v) { return used[v]; });
    RowMatrix2d UV = planar_uv(m);
    const Boundary b = find_boundary(m);
    ASSERT_EQ(b.loops.size(), 2u);
    for (int v : b.loops[1 - b.outer]) UV.row(v) *= -0.5;
    ASSERT_GT(diagnose(m, UV).flipped_faces.size() + diagnose(m, UV).boundary_crossings.size(), 0u);
    const StageResult r = repair_map(m, UV);
    expect_valid(r);
}

TEST(Repair, RealMeshesEndValid) {
    // Free holes collapse (pig: 222 flips, head: 26 in fixed-qh); the hand's cut gives 1 flip.
    struct Case {
        const char* mesh;
        const char* cut;
    };
    for (const Case& c : {Case{"pig.off", nullptr}, Case{"head.off", nullptr}, Case{"hand.off", "hand.cut"}}) {
        Mesh m = read_mesh(test::data_path(c.mesh)).mesh;
        if (c.cut) m = cut_along_edges(m, read_cut_file(test::data_path(c.cut), m.num_vertices()).edges).mesh;
        PipelineParams params;
        params.repair = true;
        Pipeline p(m, params);
        ASSERT_TRUE(p.run_all()) << c.mesh;
        ASSERT_GT(p.record(Stage::FixedQH).result.metrics.flipped, 0) << c.mesh;
        expect_valid(p.record(Stage::Repaired).result);
        EXPECT_TRUE(p.record(Stage::Repaired).result.repair.has_value());
    }
}

// The paper's last stage on `mesh` (pig's: 222 flips, its holes collapsed).
RowMatrix2d fixed_qh_map(const Mesh& mesh) {
    Pipeline p(mesh);
    EXPECT_TRUE(p.run_all());
    return p.record(Stage::FixedQH).result.UV;
}

// Rounds only, however large their regions grow (pig's first region holds 375 of its 468
// vertices, so by default the whole chart would be SCAF's).
RepairParams local_only() {
    RepairParams r;
    r.local_share = r.moving_share = std::numeric_limits<double>::infinity();  // rounds never stop for size
    r.scaf_iterations = 0;
    return r;
}

// The two attempts' first rounds run on two threads (the first attempt's round 2 too); which
// one goes on must follow from their fault counts alone. On pig the first attempt is valid
// after its round 2 and leads (its note says so), and three runs give the same map to the bit.
TEST(Repair, RacedAttemptsGiveTheSameMapEveryRun) {
    const Mesh pig = read_mesh(test::data_path("pig.off")).mesh;
    const RowMatrix2d UV = fixed_qh_map(pig);
    const StageResult first = repair_map(pig, UV, local_only());
    expect_valid(first);
    const std::string& note = first.diagnostics.notes.back();
    const size_t one = note.find("attempt 1:"), two = note.find("attempt 2");
    ASSERT_NE(two, std::string::npos) << note;
    // The first attempt's round 1 leaves faults; its round 2 runs beside the second attempt's
    // round 1 and is valid, so the first leads, however the two threads' times fall.
    EXPECT_NE(note.substr(one, two - one).find("round 2: 463 free vertices, 6 hole fans, no scaffold, 60 Newton steps, 0 faults left"),
              std::string::npos) << note;
    for (int run = 0; run < 2; ++run) EXPECT_EQ((repair_map(pig, UV, local_only()).UV - first.UV).norm(), 0.0);
}

// femur (cut by auto_cut): the first attempt leads after round 1 (177 faults against 205) and
// its round 2 would not be local, so SCAF starts on its own thread while the second attempt's
// round 2 runs beside it (on one core each until that ends; here it is refused at once, for its
// size). Nothing may depend on when the rounds end (SCAF's thread count changes then): two runs
// give the same bits. (bull's perturbed maps ran so until the rounds' mean value start made
// them valid in their first round.)
Mesh femur_cut() {
    const Mesh closed = read_mesh(test::data_path("femur.off")).mesh;
    return cut_along_edges(closed, auto_cut(closed).edges).mesh;
}

TEST(Repair, WholeChartBesideTheOtherAttemptGivesTheSameMapEveryRun) {
    const Mesh femur = femur_cut();
    const RowMatrix2d UV = fixed_qh_map(femur);
    const StageResult first = repair_map(femur, UV);
    const std::string& note = first.diagnostics.notes.back();
    EXPECT_NE(note.find("beside the other attempt's rounds): "), std::string::npos) << note;
    const size_t two = note.find("attempt 2");
    ASSERT_NE(two, std::string::npos) << note;
    EXPECT_NE(note.find("round 2", two), std::string::npos) << note;  // the second attempt went on beside SCAF
    EXPECT_EQ((repair_map(femur, UV).UV - first.UV).norm(), 0.0);
}

// A cancel from SCAF's own thread must end the repair with CancelledError, the rounds beside it
// stopped too (a thread left running would hang the test). The threads other than the caller's
// ask the second attempt's round 1 first, SCAF after it, each a fixed number of times: a run
// without a cancel counts them, and the cancel comes 5 asks before their end, inside SCAF.
TEST(Repair, CancelFromTheWholeChartBesideTheRoundsStopsEverything) {
    const Mesh femur = femur_cut();
    const RowMatrix2d UV = fixed_qh_map(femur);
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<int> others{0}, limit{std::numeric_limits<int>::max()};
    RepairParams params;
    params.keep_going = [&] { return std::this_thread::get_id() == caller || ++others < limit; };
    repair_map(femur, UV, params);
    ASSERT_GT(others.load(), 20);
    limit = others - 5;
    others = 0;
    EXPECT_THROW(repair_map(femur, UV, params), CancelledError);
}

// A round that cuts the faults by blowing the other faces up is no gain: with rounds only, pig's
// first attempt's round 1 leaves 23 of its 222 faults but takes the other faces' area from 0.92
// to 1.86; it is rejected, and the repair goes on (the second attempt) to a valid map that is
// not blown up. (anchor's fourth round, valid at area 4.05, showed it until the rounds' mean
// value start made anchor valid in its second round.)
TEST(Repair, BlownUpRoundIsRejected) {
    const Mesh pig = read_mesh(test::data_path("pig.off")).mesh;
    const StageResult r = repair_map(pig, fixed_qh_map(pig), local_only());
    expect_valid(r);
    const RepairOutcome& v = *r.repair;
    const double before = v.unflipped_before.area_log_abs_mean;  // not blown up, by blown_up()'s rule
    EXPECT_LT(v.unflipped_after.area_log_abs_mean, std::max(2.0 * before, before + 0.5));
    const std::string& note = r.diagnostics.notes.back();
    EXPECT_NE(note.find("(rejected: area_log_abs_mean"), std::string::npos) << note;
}

// pig's four holes collapse in fixed-qh (222 flips). Reopened by a region that keeps its input
// shape, the faces around them are stretched (unflipped area_log_abs_mean 0.92 -> 1.11); the
// polish lets the region aim for the surface, and the map must stay valid while it gets back to
// the input's area distortion.
TEST(Repair, PolishBringsReopenedHolesBackToTheSurface) {
    const Mesh pig = read_mesh(test::data_path("pig.off")).mesh;
    const RowMatrix2d UV = fixed_qh_map(pig);
    RepairParams plain = local_only();
    plain.polish = false;
    const StageResult kept = repair_map(pig, UV, plain), polished = repair_map(pig, UV, local_only());
    expect_valid(kept);
    expect_valid(polished);
    const RepairOutcome &k = *kept.repair, &q = *polished.repair;
    EXPECT_GT(k.unflipped_after.area_log_abs_mean, 1.1 * k.unflipped_before.area_log_abs_mean);
    EXPECT_LT(q.unflipped_after.area_log_abs_mean, 1.05 * q.unflipped_before.area_log_abs_mean);
    EXPECT_LT(q.unflipped_after.qc_mean, q.unflipped_before.qc_mean);
    std::string notes;
    for (const std::string& n : polished.diagnostics.notes) notes += n + "\n";
    EXPECT_NE(notes.find("polished"), std::string::npos) << notes;
}

// A region that would hold more than a quarter of the chart is not local any more: SCAF solves
// the whole chart from a mean value embedding. pig's first region would hold 375 of 468 vertices;
// SCAF must end valid, and below the input's area distortion, as it aims for the surface
// everywhere (measured: 0.92 -> 0.77, qc 8.8 -> 2.2).
TEST(Repair, WholeChartWhenTheRegionIsNotLocal) {
    const Mesh pig = read_mesh(test::data_path("pig.off")).mesh;
    const RowMatrix2d UV = fixed_qh_map(pig);
    const StageResult r = repair_map(pig, UV);
    expect_valid(r);
    const RepairOutcome& v = *r.repair;
    EXPECT_LT(v.unflipped_after.area_log_abs_mean, v.unflipped_before.area_log_abs_mean);
    EXPECT_LT(v.unflipped_after.qc_mean, v.unflipped_before.qc_mean);
    std::string notes;
    for (const std::string& n : r.diagnostics.notes) notes += n + "\n";
    // Its input's outer loop has no crossing, and the embedding inside it folds nothing.
    EXPECT_NE(notes.find("whole chart (SCAF from a mean value embedding inside the input's outer loop"), std::string::npos)
        << notes;
    // Solved from scratch, the map is moved onto the input (over the vertices of the faces that
    // were not flipped): same centroid, no rotation left between them.
    const StageDiagnostics in = diagnose(pig, UV);
    std::vector<char> kept(pig.num_faces(), 1), use(pig.num_vertices(), 0);
    for (const std::vector<int>& bad : {in.flipped_faces, in.degenerate_faces})
        for (int f : bad) kept[f] = 0;
    for (int f = 0; f < pig.num_faces(); ++f)
        if (kept[f])
            for (int c = 0; c < 3; ++c) use[pig.F(f, c)] = 1;
    Eigen::RowVector2d ca = Eigen::RowVector2d::Zero(), cb = Eigen::RowVector2d::Zero();
    const int count = int(std::count(use.begin(), use.end(), 1));
    for (int v = 0; v < pig.num_vertices(); ++v)
        if (use[v]) ca += r.UV.row(v) / count, cb += UV.row(v) / count;
    EXPECT_LT((ca - cb).norm(), 1e-9 * (UV.colwise().maxCoeff() - UV.colwise().minCoeff()).norm());
    double dot = 0.0, cross = 0.0;
    for (int v = 0; v < pig.num_vertices(); ++v) {
        if (!use[v]) continue;
        const Eigen::RowVector2d a = r.UV.row(v) - ca, b = UV.row(v) - cb;
        dot += a.dot(b);
        cross += a.x() * b.y() - a.y() * b.x();
    }
    EXPECT_NEAR(std::atan2(cross, dot), 0.0, 1e-9);
    // Without it, the rounds stop at once and the faults stay.
    RepairParams none;
    none.scaf_iterations = 0;
    EXPECT_GT(repair_map(pig, UV, none).metrics.flipped, 0);
}

// With WholeChartGoal::Input, SCAF stops once the whole chart is as good as its input was on
// the faces that were no fault: no flipped or degenerate face, and qc_mean and area_log_abs_mean
// over all faces at most the input's there. Settled (the default) goes on to SCAF's own end:
// more scaffolds and a map less distorted still (measured on pig: area_log_abs_mean 0.90 ->
// 0.79 over all faces).
TEST(Repair, WholeChartStopsOnceAsGoodAsItsInput) {
    const Mesh pig = read_mesh(test::data_path("pig.off")).mesh;
    const RowMatrix2d UV = fixed_qh_map(pig);
    RepairParams input;
    input.whole_chart_goal = WholeChartGoal::Input;
    const StageResult near = repair_map(pig, UV, input), full = repair_map(pig, UV);
    expect_valid(near);
    expect_valid(full);
    const RepairOutcome& v = *near.repair;
    const DistortionSummary a = distortion_summary(pig.V, pig.F, near.UV, pig.F);
    const DistortionSummary b = distortion_summary(pig.V, pig.F, full.UV, pig.F);
    EXPECT_LE(a.qc_mean, v.unflipped_before.qc_mean);
    EXPECT_LE(a.area_log_abs_mean, v.unflipped_before.area_log_abs_mean);
    EXPECT_LT(b.area_log_abs_mean, 0.95 * a.area_log_abs_mean);
    auto scaffolds = [](const StageResult& r) {
        const std::string& note = r.diagnostics.notes.back();
        const size_t at = note.find(" scaffolds, ");
        if (at == std::string::npos) {
            ADD_FAILURE() << "no scaffold count in: " << note;
            return -1;
        }
        return std::stoi(note.substr(note.rfind(' ', at - 1) + 1));
    };
    EXPECT_LT(scaffolds(near), scaffolds(full));
}

// pig's ARAP-refined map (20 steps from stage 1) flips 211 faces and has less area distortion
// than SCAF's minimum at the default area weight (0.44 against 0.79 on the other faces): the
// whole-chart solve raises the weight until both ratios are within the bar (+4% each), where
// the default weight alone missed it by 78% in area.
TEST(Repair, AreaWeightIsRaisedWhereScafMissesTheBar) {
    const Mesh pig = read_mesh(test::data_path("pig.off")).mesh;
    PipelineParams params;
    params.refine_iterations = 20;
    params.repair = true;
    Pipeline p(pig, params);
    ASSERT_TRUE(p.run_all());
    const StageResult& r = p.record(Stage::Repaired).result;
    expect_valid(r);
    EXPECT_TRUE(kept_the_rest(r)) << r.diagnostics.notes.back();
    EXPECT_NE(r.diagnostics.notes.back().find("area weight raised to "), std::string::npos) << r.diagnostics.notes.back();
    // The default map's repair is within the bar at the default weight: nothing raised there.
    const StageResult plain = repair_map(pig, fixed_qh_map(pig));
    EXPECT_EQ(plain.diagnostics.notes.back().find("area weight raised"), std::string::npos);
}

// Whatever the repair gives back, the user must hear of a shortfall: faults left, or the faces
// that needed no repair made more than 10% worse. pig's rounds alone without the polish reopen
// its holes at the cost of the faces around them (PolishBringsReopenedHolesBackToTheSurface);
// its default repair is less distorted than its input; without SCAF its faults stay.
TEST(Repair, WarnsOfFaultsLeftAndOfWorseDistortion) {
    auto rose = [](const StageResult& r) {
        const RepairOutcome& v = *r.repair;
        return v.unflipped_after.qc_mean > 1.1 * v.unflipped_before.qc_mean ||
               v.unflipped_after.area_log_abs_mean > 1.1 * v.unflipped_before.area_log_abs_mean;
    };
    auto warned = [](const StageResult& r, const std::string& what) {
        for (const std::string& w : r.diagnostics.warnings)
            if (w.find(what) != std::string::npos) return true;
        return false;
    };
    const Mesh pig = read_mesh(test::data_path("pig.off")).mesh;
    const RowMatrix2d UV = fixed_qh_map(pig);
    RepairParams unpolished = local_only();
    unpolished.polish = false;
    RepairParams none;
    none.scaf_iterations = 0;
    const StageResult worse = repair_map(pig, UV, unpolished), fine = repair_map(pig, UV), left = repair_map(pig, UV, none);
    expect_valid(worse);
    expect_valid(fine);
    EXPECT_TRUE(rose(worse));
    EXPECT_FALSE(rose(fine));
    EXPECT_TRUE(warned(worse, "more distorted"));
    EXPECT_FALSE(warned(fine, "more distorted"));
    EXPECT_FALSE(warned(worse, "incomplete") || warned(fine, "incomplete"));
    ASSERT_GT(left.metrics.flipped, 0);
    EXPECT_TRUE(warned(left, "repair incomplete: "));
}

// Fewer faults bought with slivers is no repair: femur cut with 2 branches, the rounds end at
// 145 faults (from 192) but qc_mean 1.74 -> 9.7e7 on the other faces, so without SCAF the input
// comes back, with the faults and the reason named. SCAF (by default) makes it valid, with the
// other faces' area 0.48 -> 0.78: kept, and warned. (Its map has one face squeezed to a sliver,
// which the rigid motion onto the input had flipped: 1 fault was left until SCAF's own placement
// was kept where the motion makes faults, repair.cpp's placed().)
TEST(Repair, FaultsTradedForSliversAreNoRepair) {
    const Mesh closed = read_mesh(test::data_path("femur.off")).mesh;
    const Mesh femur = cut_along_edges(closed, auto_cut(closed, {2, false}).edges).mesh;
    const RowMatrix2d UV = fixed_qh_map(femur);
    RepairParams rounds_only;
    rounds_only.scaf_iterations = 0;
    const StageResult r = repair_map(femur, UV, rounds_only);
    EXPECT_EQ(r.UV, UV);
    ASSERT_FALSE(r.diagnostics.warnings.empty());
    EXPECT_NE(r.diagnostics.warnings.front().find("repair incomplete"), std::string::npos);
    EXPECT_NE(r.diagnostics.notes.back().find("best map rejected (qc_mean"), std::string::npos)
        << r.diagnostics.notes.back();
    const StageResult whole = repair_map(femur, UV);
    const RepairOutcome& v = *whole.repair;
    EXPECT_EQ(v.faults_after, 0);
    expect_valid(whole);
    auto warned = [&](const std::string& what) {
        return std::any_of(whole.diagnostics.warnings.begin(), whole.diagnostics.warnings.end(),
                           [&](const std::string& w) { return w.find(what) != std::string::npos; });
    };
    EXPECT_FALSE(warned("repair incomplete"));
    EXPECT_TRUE(warned("more distorted"));
}

// Every `stride`-th face removed where it shares no vertex with one removed before (as
// tests/bench/punch_holes.py does), then every hole joined to the outer loop: a disk whose
// repair starts SCAF in the circle (the boundary of the free stages crosses itself).
Mesh punched_and_cut_open(Mesh mesh, int stride) {
    std::vector<char> used(mesh.num_vertices(), 0), drop(mesh.num_faces(), 0);
    for (int f = 0; f < mesh.num_faces(); f += stride) {
        if (used[mesh.F(f, 0)] || used[mesh.F(f, 1)] || used[mesh.F(f, 2)]) continue;
        drop[f] = 1;
        for (int c = 0; c < 3; ++c) used[mesh.F(f, c)] = 1;
    }
    RowMatrix3i F(mesh.num_faces() - std::count(drop.begin(), drop.end(), 1), 3);
    for (int f = 0, k = 0; f < mesh.num_faces(); ++f)
        if (!drop[f]) F.row(k++) = mesh.F.row(f);
    mesh.F = F;
    return cut_along_edges(mesh, auto_cut(mesh, {0, true}).edges).mesh;
}

// The fallback chain's repairs of one mesh share SCAF's solve from the circle (CircleChartMemo):
// the hand with every 29th face removed and its holes cut open starts SCAF in the circle from
// fixed-qh's and free-qh's maps alike. With the memo, free-qh's repair takes fixed-qh's solve and
// says so; its map is the one free-qh's own solve gives (placed onto free-qh's map both times).
TEST(Repair, CircleChartIsSolvedOncePerMesh) {
    const Mesh disk = punched_and_cut_open(read_mesh(test::data_path("hand.off")).mesh, 29);
    Pipeline p(disk);
    ASSERT_TRUE(p.run_all());
    const RowMatrix2d& fixed = p.record(Stage::FixedQH).result.UV;
    const RowMatrix2d& free = p.record(Stage::FreeQH).result.UV;
    RepairParams shared;
    shared.circle_chart = make_circle_chart_memo();
    const StageResult a = repair_map(disk, fixed, shared), b = repair_map(disk, free, shared), c = repair_map(disk, free);
    for (const StageResult* r : {&a, &b, &c}) {
        expect_valid(*r);
        EXPECT_NE(r->diagnostics.notes.back().find("inside a circle"), std::string::npos) << r->diagnostics.notes.back();
    }
    const std::string reused = "inside a circle, as an earlier stage's repair solved it";
    EXPECT_EQ(a.diagnostics.notes.back().find(reused), std::string::npos);
    EXPECT_NE(b.diagnostics.notes.back().find(reused), std::string::npos) << b.diagnostics.notes.back();
    EXPECT_EQ(c.diagnostics.notes.back().find(reused), std::string::npos);
    const double size = (c.UV.colwise().maxCoeff() - c.UV.colwise().minCoeff()).norm();
    EXPECT_LE((b.UV - c.UV).cwiseAbs().maxCoeff(), 1e-6 * size);
}

// Every 40th face of camel removed where it shares no vertex with another (461 holes), the holes
// cut open: fixed-qh has 384 faults, and SCAF's valid map, though over the bar (area 0.21 ->
// 0.82 on the other faces, symmetric Dirichlet 10), is taken as the only valid map. It had been
// rejected, and the Pipeline then took the circle's map at qc_mean 36.9 after 22 s.
TEST(PipelineBeyondPaper, ValidButDistortedScafMapBeatsTheCirclesMap) {
    const Mesh disk = punched_and_cut_open(read_mesh(test::data_path("camel.off")).mesh, 40);
    PipelineParams params;
    params.repair = true;
    Pipeline p(disk, params);
    ASSERT_TRUE(p.run_all());
    const StageRecord& rec = p.record(Stage::Repaired);
    EXPECT_EQ(*rec.source, Stage::FixedQH);
    expect_valid(rec.result);
    EXPECT_LT(rec.result.metrics.qc_mean, 5.0);
    EXPECT_LT(rec.result.metrics.sym_dirichlet, kSqueezedDirichlet);
    EXPECT_NE(rec.result.diagnostics.notes.back().find("taken, the only valid map"), std::string::npos)
        << rec.result.diagnostics.notes.back();
}

// The 60 by 60 plane with 841 one-quad holes cut open: every free stage's boundary crosses
// itself, and SCAF's valid map from the circle is squeezed (qc_mean 28, area 4.9, symmetric
// Dirichlet in the hundreds) but not collapsed (kCollapsedDirichlet). It had been rejected, and
// the Pipeline took the circle's own map, at qc_mean 1,561.
TEST(PipelineBeyondPaper, SqueezedScafMapBeatsACollapsedCircle) {
    const Mesh plane = test::holed_plane(60, 2);
    const Mesh disk = cut_along_edges(plane, auto_cut(plane, {0, true}).edges).mesh;
    PipelineParams params;
    params.repair = true;
    Pipeline p(disk, params);
    ASSERT_TRUE(p.run_all());
    const StageRecord& rec = p.record(Stage::Repaired);
    expect_valid(rec.result);
    EXPECT_NE(*rec.source, Stage::Circle);
    EXPECT_LT(rec.result.metrics.qc_mean, 100.0);
    EXPECT_GT(p.record(Stage::Circle).result.metrics.qc_mean, 1000.0);
    EXPECT_GT(rec.result.metrics.sym_dirichlet, kSqueezedDirichlet);
    EXPECT_LT(rec.result.metrics.sym_dirichlet, kCollapsedDirichlet);
}

// A round's scaffold counts towards its size: anchor's second round frees 299 of the chart's
// 735 vertices (under half), but with its scaffold's moving vertices it would move 1,515, more
// than the chart has, so at local_share 0.5 and moving_share 1 the rounds stop there and SCAF
// solves the whole chart.
TEST(Repair, MovingScaffoldCountsTowardsTheRoundsSize) {
    const Mesh closed = read_mesh(test::data_path("anchor.off")).mesh;
    const Mesh cut = cut_along_edges(closed, auto_cut(closed).edges).mesh;
    Pipeline p(cut);
    ASSERT_TRUE(p.run_all());
    RepairParams half;
    half.local_share = 0.5;
    half.moving_share = 1.0;
    // The curl that makes anchor's outer crossing is straightened before round 2, which then
    // needs no scaffold and ends valid (OUTER CURLS in rounds.h).
    const StageResult curled = repair_map(cut, p.record(Stage::FixedQH).result.UV, half);
    expect_valid(curled);
    EXPECT_NE(curled.diagnostics.notes.front().find("round 2: 299 free vertices, 0 hole fans, no scaffold (the outer "
                                                    "loop's curls straightened)"),
              std::string::npos)
        << curled.diagnostics.notes.front();
    half.straighten_outer_curls = false;  // the scaffold round, whose size is what this tests
    const StageResult r = repair_map(cut, p.record(Stage::FixedQH).result.UV, half);
    expect_valid(r);
    const std::string& note = r.diagnostics.notes.front();
    EXPECT_NE(note.find("round 2 would move"), std::string::npos) << note;
    EXPECT_EQ(note.find("round 2:"), std::string::npos) << note;
    // anchor's input loop has a curl, and the embedding inside it folds near the loop's reflex
    // corners: straightened and untangled there, SCAF starts inside that loop, not a circle.
    EXPECT_NE(note.find("whole chart (SCAF from a mean value embedding inside the input's outer loop, 1 curls of it "
                        "straightened"),
              std::string::npos)
        << note;
    EXPECT_NE(note.find("folds there untangled"), std::string::npos) << note;
}

// lion's free holes collapse in fixed-qh (107 faults). Its first region's Tutte start has over
// half of its triangles inverted (every local repair that works started below a quarter): the
// rounds are skipped, and SCAF alone must end valid. The maps are as before; the rounds had
// taken 0.13 s before they were given up as hopeless.
TEST(Repair, HopelessStartGoesToTheWholeChartAtOnce) {
    const Mesh lion = read_mesh(test::data_path("lion.off")).mesh;
    const StageResult r = repair_map(lion, fixed_qh_map(lion));
    expect_valid(r);
    const std::string& note = r.diagnostics.notes.front();
    EXPECT_NE(note.find("attempt 1: round 1 starts with over a third of its triangles inverted: left to the whole chart"),
              std::string::npos)
        << note;
    EXPECT_EQ(note.find("Newton steps"), std::string::npos) << note;  // no round ran
    EXPECT_NE(note.find("whole chart (SCAF"), std::string::npos) << note;
}

// A loop on a circle whose vertices 5 and 6 swapped places: edges 4 and 6 cross (a curl two
// edges long). Straightened, it is simple again, and only those two vertices moved, onto an arc
// between vertices 4 and 7 that bulges outward. A crossing of two far parts of the loop (a
// figure eight) is no curl: left, and said so.
TEST(StraightenCurls, SmallCurlIsStraightenedAndFarCrossingIsLeft) {
    const int n = 16;
    RowMatrix3d V(n, 3);
    for (int k = 0; k < n; ++k) V.row(k) << std::cos(2 * M_PI * k / n), std::sin(2 * M_PI * k / n), 0.0;
    std::vector<int> loop(n);
    std::iota(loop.begin(), loop.end(), 0);
    const std::vector<std::vector<int>> loops{loop};
    std::vector<std::vector<int>> edges{loop};  // each edge named by its index
    RowMatrix2d X = V.leftCols(2);
    X.row(5).swap(X.row(6));
    ASSERT_EQ(boundary_self_intersections(loops, edges, X).size(), 1u);
    RowMatrix2d Y = X;
    EXPECT_EQ(straighten_curls(loop, V, n / 8, Y), 1);
    EXPECT_TRUE(boundary_self_intersections(loops, edges, Y).empty());
    for (int k = 0; k < n; ++k) {
        if (k != 5 && k != 6) { EXPECT_EQ(Y.row(k), X.row(k)) << k; }
    }
    for (int k : {5, 6}) {  // outside the chord from 4 to 7, inside the circle's radius 1.2
        const Eigen::RowVector2d chord = X.row(7) - X.row(4), r = Y.row(k) - X.row(4);
        EXPECT_LT(chord.x() * r.y() - chord.y() * r.x(), 0.0) << k;
        EXPECT_LT(Y.row(k).norm(), 1.2) << k;
    }
    // A figure eight (a lemniscate): its two lobes cross at the middle, 8 edges apart either way.
    RowMatrix2d lemniscate(n, 2);
    for (int k = 0; k < n; ++k) {
        const double t = 2 * M_PI * k / n;
        lemniscate.row(k) << std::sin(t), std::sin(t) * std::cos(t);
    }
    ASSERT_FALSE(boundary_self_intersections(loops, edges, lemniscate).empty());
    EXPECT_EQ(straighten_curls(loop, V, n / 8, lemniscate), -1);
}

// SCAF's scaffold: the constrained Delaunay triangulation between a non-convex loop (a
// five-pointed star) and the square around it must tile exactly the square minus the star,
// every triangle positive; a loop that crosses itself (a figure eight) gets none.
// A vertex pushed onto an edge of its own loop: the contact step is where it first touches,
// and the real crossing test agrees on either side of it.
TEST(BoundaryContact, FirstVertexEdgeContactBoundsTheStep) {
    const std::vector<std::vector<int>> loops{{0, 1, 2, 3}};
    const std::vector<std::vector<int>> faces{{0, 0, 0, 0}};
    RowMatrix2d X(4, 2);
    X << 0, 0, 4, 0, 4, 2, 2, 2;
    RowMatrix2d D = RowMatrix2d::Zero(4, 2);
    EXPECT_EQ(boundary_contact_step(loops, X, D), 1.0);  // nothing moves
    D.row(3) << 0, -4;                                     // vertex 3 down onto edge 0-1 at t = 1/2
    EXPECT_NEAR(boundary_contact_step(loops, X, D), 0.5, 1e-12);
    EXPECT_TRUE(boundary_self_intersections(loops, faces, RowMatrix2d(X + 0.45 * D)).empty());
    EXPECT_FALSE(boundary_self_intersections(loops, faces, RowMatrix2d(X + 0.55 * D)).empty());
    EXPECT_EQ(boundary_contact_step(loops, X, RowMatrix2d(0.25 * D)), 1.0);  // stops short of it
    D.rowwise() = Eigen::RowVector2d(3, -1);                                // a translation touches nothing
    EXPECT_EQ(boundary_contact_step(loops, X, D), 1.0);
    D.setZero();  // the edge moving onto a still vertex: edge 0-1 up onto vertex 3 at t = 1/4
    D.row(0) << 0, 8;
    D.row(1) << 0, 8;
    EXPECT_NEAR(boundary_contact_step(loops, X, D), 0.25, 1e-12);
}

// On a wiggly 200-gon whose vertices move at random: no crossing before the bound, and the grid's
// answer is the one its long-step path (every box over its cell limit, tested against all) gives.
TEST(BoundaryContact, GridAgreesWithTheSearchOverEveryEdge) {
    const int n = 200;
    std::vector<std::vector<int>> loops(1);
    std::vector<std::vector<int>> faces(1, std::vector<int>(n, 0));
    RowMatrix2d X(n, 2), D = RowMatrix2d::Zero(n, 2);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> noise(-1.0, 1.0);
    for (int k = 0; k < n; ++k) {
        const double a = 2.0 * M_PI * k / n, r = 1.0 + 0.05 * std::sin(17.0 * a);
        X.row(k) << r * std::cos(a), r * std::sin(a);
        loops[0].push_back(k);
        if (k % 3 == 0) D.row(k) << 0.2 * noise(random), 0.2 * noise(random);
    }
    const double t = boundary_contact_step(loops, X, D);
    ASSERT_GT(t, 0.0);
    ASSERT_LT(t, 1.0);  // such steps do make the loop touch itself
    for (double s = 0.05; s < 1.0; s += 0.05)
        EXPECT_TRUE(boundary_self_intersections(loops, faces, RowMatrix2d(X + s * t * D)).empty()) << s;
    EXPECT_NEAR(boundary_contact_step(loops, X, RowMatrix2d(1e3 * D)), t / 1e3, 1e-12);
}

TEST(Scaffold, ExteriorTriangulationTilesTheSquareMinusTheChart) {
    const int m = 10;
    RowMatrix2d X(m, 2);
    std::vector<int> loop;
    for (int k = 0; k < m; ++k) {
        const double r = k % 2 ? 0.4 : 1.0, a = 2.0 * M_PI * k / m;
        X.row(k) << r * std::cos(a), r * std::sin(a);
        loop.push_back(k);
    }
    const Scaffold s = triangulate_exterior(X, loop, m, 1.5);
    ASSERT_GT(s.F.rows(), 0);
    double star = 0.0, covered = 0.0;
    for (int k = 0; k < m; ++k) star += 0.5 * (X(k, 0) * X((k + 1) % m, 1) - X((k + 1) % m, 0) * X(k, 1));
    RowMatrix2d all(m + 4, 2);
    all << X, s.X;
    for (int t = 0; t < s.F.rows(); ++t) {
        const Eigen::RowVector2d a = all.row(s.F(t, 1)) - all.row(s.F(t, 0)), b = all.row(s.F(t, 2)) - all.row(s.F(t, 0));
        const double twice = a.x() * b.y() - a.y() * b.x();
        EXPECT_GT(twice, 0.0);
        covered += 0.5 * twice;
    }
    const double side = s.X(1, 0) - s.X(0, 0);
    EXPECT_NEAR(covered, side * side - star, 1e-9);
    RowMatrix2d eight(4, 2);
    eight << 0, 0, 1, 1, 1, 0, 0, 1;  // edges 0-1 and 2-3 cross
    EXPECT_EQ(triangulate_exterior(eight, {0, 1, 2, 3}, 4).F.rows(), 0);
}

// Repairs `disk` once to count its progress calls (they come from every thread of the repair),
// then again with a cancel `from_end` calls before the last: the stage must end cancelled and
// stale, every thread stopped, and run again. `note` must be in the first run's log.
void expect_late_cancel_stops_the_repair(const Mesh& disk, int from_end, const std::string& note) {
    PipelineParams params;
    params.repair = true;
    Pipeline p(disk, params);
    std::atomic<int> calls{0};
    p.set_progress([&](Stage s, double) { return s != Stage::Repaired || ++calls > 0; });
    ASSERT_TRUE(p.run_all());
    ASSERT_NE(p.record(Stage::Repaired).result.diagnostics.notes.front().find(note), std::string::npos);
    const int total = calls;
    ASSERT_GT(total, 5);  // the rounds ask a few times, SCAF once per scaffold and Newton run
    p.set_params([&] { PipelineParams q = params; q.repair_polish = false; return q; }());  // stale again
    calls = 0;
    p.set_progress([&](Stage s, double) { return s != Stage::Repaired || ++calls < total - from_end; });
    EXPECT_FALSE(p.run_all());
    EXPECT_TRUE(p.cancelled());
    EXPECT_EQ(p.record(Stage::Repaired).state, StageState::Stale);
    p.set_progress(nullptr);
    EXPECT_TRUE(p.run_all());
}

// pig's repair is SCAF's (WholeChartWhenTheRegionIsNotLocal): a "stop" at the repair's last
// question (the one before the pipeline's own after the stage) must stop it, not hand back a map.
TEST(PipelineBeyondPaper, CancelStopsTheWholeChartSolve) {
    expect_late_cancel_stops_the_repair(read_mesh(test::data_path("pig.off")).mesh, 1, "whole chart (SCAF");
}

TEST(PipelineBeyondPaper, CancelStopsARunningRepair) {
    Mesh pig = read_mesh(test::data_path("pig.off")).mesh;
    PipelineParams params;
    params.repair = true;
    Pipeline p(pig, params);
    int repair_calls = 0;  // the first call comes before the stage, the next ones from its rounds
    p.set_progress([&](Stage s, double) { return s != Stage::Repaired || ++repair_calls < 2; });
    EXPECT_FALSE(p.run_all());
    EXPECT_TRUE(p.cancelled());
    EXPECT_EQ(repair_calls, 2);
    EXPECT_EQ(p.record(Stage::FixedQH).state, StageState::Done);
    EXPECT_EQ(p.record(Stage::Repaired).state, StageState::Stale);  // not Failed: it may run again
    p.set_progress(nullptr);
    EXPECT_TRUE(p.run_all());
    EXPECT_EQ(p.record(Stage::Repaired).result.metrics.flipped, 0);
}

TEST(Refine, ArapEnergyTwoWaysAndItFalls) {
    const Mesh h = hemisphere(10, 32);
    Pipeline p(h);
    ASSERT_TRUE(p.run_to(Stage::FreeConformal));
    const RowMatrix2d& UV1 = p.record(Stage::FreeConformal).result.UV;
    // Directly: sum over faces of |A_t| |J - R|^2 with J from the flat triangle to UV.
    const FaceTensors t = face_tensors(h, UV1);
    double direct = 0.0;
    for (int f = 0; f < h.num_faces(); ++f) {
        const Eigen::Matrix2d D3 = edge_matrix(t.flat[f]), D2 = edge_matrix(t.planar[f]);
        const Eigen::Matrix2d J = D2 * D3.inverse();
        direct += face_area(h, f) * (J - polar_orthogonal(J)).squaredNorm();
    }
    EXPECT_NEAR(arap_energy(h, UV1), direct, 1e-9 * direct);
    SolverCache cache;
    const StageResult r = refine_arap(h, UV1, RefineParams{5, 1e-12}, &cache);
    EXPECT_LT(arap_energy(h, r.UV), arap_energy(h, UV1));
    const StageResult one = refine_arap(h, UV1, RefineParams{1, 1e-12}, &cache);
    EXPECT_LE(arap_energy(h, r.UV), arap_energy(h, one.UV));
    EXPECT_TRUE(one.solve.reused_factor || r.solve.reused_factor);  // the same matrix every step
}

TEST(Spacing, UniformAndSqrtLength) {
    Mesh m = grid(4, 1, 4.0, 0.25);  // long bottom edges, short sides
    const Boundary b = find_boundary(m);
    const std::vector<int>& loop = b.loops[b.outer];
    const int n = int(loop.size());
    const RowMatrix2d U = circle_boundary(m.V, loop, Spacing::Uniform);
    for (int k = 0; k < n; ++k) EXPECT_NEAR(std::atan2(U(k, 1), U(k, 0)), std::remainder(2 * M_PI * k / n, 2 * M_PI), 1e-12);
    // The short side edges (length 0.25 against 1.0) get a quarter of an edge's arc by arc
    // length, half by sqrt-length, a full share uniformly.
    auto arc = [&](const RowMatrix2d& P, int k) {
        return std::acos(std::clamp(P.row(k).dot(P.row((k + 1) % n)), -1.0, 1.0));
    };
    const RowMatrix2d A = circle_boundary(m.V, loop, Spacing::ArcLength), S = circle_boundary(m.V, loop, Spacing::SqrtLength);
    auto length = [&](int k) { return (m.V.row(loop[(k + 1) % n]) - m.V.row(loop[k])).norm(); };
    int long_edge = 0;
    while (std::abs(length(long_edge) - 1.0) > 1e-12) ++long_edge;
    int short_edges = 0;
    for (int k = 0; k < n; ++k) {
        if (std::abs(length(k) - 0.25) > 1e-12) continue;
        ++short_edges;
        EXPECT_NEAR(arc(A, k) / arc(A, long_edge), 0.25, 1e-9);
        EXPECT_NEAR(arc(S, k) / arc(S, long_edge), 0.5, 1e-9);
        EXPECT_NEAR(arc(U, k) / arc(U, long_edge), 1.0, 1e-9);
    }
    EXPECT_EQ(short_edges, 2);
}

TEST(PipelineBeyondPaper, OffByDefaultAndStaleOnlyWhereChanged) {
    const Mesh h = hemisphere(6, 20);
    Pipeline p(h);
    ASSERT_TRUE(p.run_all());
    EXPECT_EQ(p.record(Stage::Refined).state, StageState::Skipped);
    EXPECT_EQ(p.record(Stage::Repaired).state, StageState::Skipped);
    PipelineParams params = p.params();
    params.repair = true;
    p.set_params(params);
    EXPECT_EQ(p.record(Stage::FixedQH).state, StageState::Done);
    EXPECT_EQ(p.record(Stage::Repaired).state, StageState::Stale);
    ASSERT_TRUE(p.run_all());
    EXPECT_EQ(p.record(Stage::Repaired).result.UV, p.record(Stage::FixedQH).result.UV);  // nothing to repair
    params.refine_iterations = 3;
    p.set_params(params);
    EXPECT_EQ(p.record(Stage::Refined).state, StageState::Stale);
    ASSERT_TRUE(p.run_all());
    EXPECT_EQ(params.repair_source(), Stage::Refined);
    EXPECT_EQ(p.record(Stage::Repaired).result.UV, p.record(Stage::Refined).result.UV);
    params.repair_whole_chart = WholeChartGoal::Input;
    p.set_params(params);
    EXPECT_EQ(p.record(Stage::Refined).state, StageState::Done);
    EXPECT_EQ(p.record(Stage::Repaired).state, StageState::Stale);
    ASSERT_TRUE(p.run_all());
    params.spacing = Spacing::Uniform;
    p.set_params(params);
    EXPECT_EQ(p.record(Stage::Circle).state, StageState::Stale);
}

TEST(PipelineBeyondPaper, RepairFromASkippedStageFailsWithItsName) {
    const Mesh h = hemisphere(6, 20);
    PipelineParams params;
    params.fixed_qh = false;
    params.repair = true;
    params.repair_from = Stage::FixedQH;
    Pipeline p(h, params);
    EXPECT_FALSE(p.run_all());
    EXPECT_EQ(p.record(Stage::Repaired).state, StageState::Failed);
    EXPECT_NE(p.record(Stage::Repaired).error.find("fixed-qh"), std::string::npos) << p.record(Stage::Repaired).error;
}

// femur, cut by --auto-cut: fixed-qh squeezes the shaft (det J 1e-21 in SCAF's start) and its
// repair leaves a fault; by default the Pipeline then repairs the earlier stages' maps, nearest
// first, and takes free-conformal's (free-qh's ends valid but its other faces more distorted),
// saying so. Asked for by name, the source is kept, faults and all. A valid but squeezed repair
// falls back too.
TEST(PipelineBeyondPaper, DefaultRepairFallsBackToAnEarlierStage) {
    const Mesh closed = read_mesh(test::data_path("femur.off")).mesh;
    const Mesh femur = cut_along_edges(closed, auto_cut(closed).edges).mesh;
    PipelineParams params;
    params.repair = true;
    Pipeline p(femur, params);
    ASSERT_TRUE(p.run_all());
    const StageRecord& rec = p.record(Stage::Repaired);
    ASSERT_TRUE(rec.source.has_value());
    EXPECT_EQ(*rec.source, Stage::FreeConformal);
    expect_valid(rec.result);
    ASSERT_FALSE(rec.result.diagnostics.warnings.empty());
    const std::string& w = rec.result.diagnostics.warnings.front();
    EXPECT_NE(w.find("from free-conformal's map instead: fixed-qh's repair left "), std::string::npos) << w;
    EXPECT_NE(w.find("free-qh's made its other faces more distorted (QC mean "), std::string::npos) << w;  // its numbers
    EXPECT_NE(w.find("free-conformal's, taken: QC mean "), std::string::npos) << w;
    const RepairOutcome& v = *rec.result.repair;
    EXPECT_LE(v.unflipped_after.area_log_abs_mean, 1.1 * v.unflipped_before.area_log_abs_mean);
    EXPECT_LE(v.unflipped_after.qc_mean, 1.1 * v.unflipped_before.qc_mean);
    // The fallback's before-values are free-conformal's own faces.
    EXPECT_NEAR(v.faults_before, double(fault_count(p.record(Stage::FreeConformal).result.diagnostics)), 0.0);

    params.repair_from = Stage::FixedQH;
    p.set_params(params);
    ASSERT_TRUE(p.run_all());
    EXPECT_EQ(*p.record(Stage::Repaired).source, Stage::FixedQH);
    EXPECT_GT(fault_count(p.record(Stage::Repaired).result.diagnostics), 0);

    // Without fixed-qh the default source is free-qh, whose repair is valid but squeezed
    // (symmetric Dirichlet 1.9e22): free-conformal's is taken again.
    params.repair_from.reset();
    params.fixed_qh = false;
    p.set_params(params);
    ASSERT_TRUE(p.run_all());
    const StageRecord& no_fixed = p.record(Stage::Repaired);
    EXPECT_EQ(*no_fixed.source, Stage::FreeConformal);
    expect_valid(no_fixed.result);
    EXPECT_LT(no_fixed.result.metrics.sym_dirichlet, 10.0);
    ASSERT_FALSE(no_fixed.result.diagnostics.warnings.empty());
    EXPECT_NE(no_fixed.result.diagnostics.warnings.front().find("free-qh's repair left faces squeezed"), std::string::npos)
        << no_fixed.result.diagnostics.warnings.front();
}

// A repair that succeeds from its default source is not repeated from another.
TEST(PipelineBeyondPaper, ValidRepairKeepsItsDefaultSource) {
    PipelineParams params;
    params.repair = true;
    Pipeline p(read_mesh(test::data_path("head.off")).mesh, params);
    ASSERT_TRUE(p.run_all());
    EXPECT_EQ(*p.record(Stage::Repaired).source, Stage::FixedQH);
    expect_valid(p.record(Stage::Repaired).result);
    for (const std::string& w : p.record(Stage::Repaired).result.diagnostics.warnings)
        EXPECT_EQ(w.find("instead"), std::string::npos) << w;
}

