// bfree_bench: speed targets as benchmarks, not timed tests (README "Performance").
//   build/tests/bench/bfree_bench                       all cases
//   build/tests/bench/bfree_bench --benchmark_filter=Path
#include <benchmark/benchmark.h>

#include "core/solve/linear_solve.h"
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <random>

#include "core/cut/auto_cut.h"
#include "core/cut/cut_mesh.h"
#include "core/cut/dijkstra.h"
#include "core/mesh/loop_subdivide.h"
#include "core/mesh/mesh_io.h"
#include "core/mesh/topology.h"
#include "core/ops/stiffness.h"
#include "core/pipeline/pipeline.h"
#include "core/repair/repair.h"

using namespace bfree;

namespace {

Mesh load(const std::string& relative) { return read_mesh(std::string(BFREE_SOURCE_DIR) + "/" + relative).mesh; }

// The bunny Loop-subdivided twice: 1.2M faces.
const Mesh& bunny_1m() {
    static const Mesh m = loop_subdivide(loop_subdivide(load("assets/bunny.off")));
    return m;
}

// CGAL's camel (19.5K faces, closed) cut automatically, then Loop-subdivided `levels` times:
// 19.5K, 78K, 312K, 1.25M faces.
const Mesh& camel_disk(int levels) {
    static std::map<int, Mesh> cache;
    auto it = cache.find(levels);
    if (it != cache.end()) return it->second;
    Mesh m = levels == 0 ? [] {
        const Mesh closed = load("tests/data/camel.off");
        return cut_along_edges(closed, auto_cut(closed).edges).mesh;
    }()
                         : loop_subdivide(camel_disk(levels - 1));
    return cache[levels] = std::move(m);
}

void BM_ShortestPath1M(benchmark::State& state) {
    const Mesh& m = bunny_1m();
    const EdgeGraph graph(m);
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> pick(0, m.num_vertices() - 1);
    size_t steps = 0;
    for (auto _ : state) {
        const std::vector<int> p = graph.shortest_path(pick(rng), pick(rng));
        steps += p.size();
        benchmark::DoNotOptimize(p.data());
    }
    state.counters["faces"] = m.num_faces();
    state.counters["path_vertices"] = benchmark::Counter(double(steps), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ShortestPath1M)->Unit(benchmark::kMillisecond)->Iterations(50);

// One vertex of degree 400K (a fan disk): the boundary walk and the half-edge lookups had
// scanned the vertex's whole run, quadratic in its degree (`bfree info` on it: over 60 s).
// Target: linear, well under a second.
void BM_BoundaryLoopsHighValence(benchmark::State& state) {
    const int n = 400000;
    RowMatrix3i F(n, 3);
    for (int i = 0; i < n; ++i) F.row(i) << 0, i + 1, i + 2;
    for (auto _ : state) {
        const auto loops = boundary_loops(F, n + 2);
        if (loops.size() != 1 || loops[0].size() != size_t(n + 2)) state.SkipWithError("wrong loops");
        benchmark::DoNotOptimize(loops.data());
    }
}
BENCHMARK(BM_BoundaryLoopsHighValence)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Pipeline(benchmark::State& state) {
    const Mesh& m = camel_disk(static_cast<int>(state.range(0)));
    std::array<double, kNumStages> seconds{};
    for (auto _ : state) {
        Pipeline p(m);
        if (!p.run_all()) state.SkipWithError("pipeline failed");
        for (int k = 0; k < kNumStages; ++k) seconds[k] = p.record(Stage(k)).result.seconds;
    }
    state.counters["faces"] = m.num_faces();
    for (int k = 0; k < kNumStages; ++k) state.counters[std::string(stage_name(Stage(k))) + "_s"] = seconds[k];
}
BENCHMARK(BM_Pipeline)->DenseRange(0, 3)->Unit(benchmark::kSecond)->Iterations(1);

// The floor any Cholesky-based method pays once: analyze + factorize + two-column solve of the
// cotangent Laplacian with one pinned vertex, through a fresh SolverCache: one CHOLMOD
// factorization on one core (the floor), with the pipeline's supernode settings unless
// `options` say otherwise. Printed with the pipeline's ratio to it.
SolverOptions one_core(bool merge_supernodes = true) {
    SolverOptions options;
    options.merge_supernodes = merge_supernodes;
    options.split_min_rows = std::numeric_limits<int>::max();
    return options;
}

double floor_seconds(const Mesh& m, SolverOptions options = one_core()) {
    const SparseMatrix L = cotan_laplacian(m);
    const SparseMatrix A = L.bottomRightCorner(L.rows() - 1, L.cols() - 1);
    const RowMatrix2d B = RowMatrix2d::Random(A.rows(), 2);
    const auto t0 = std::chrono::steady_clock::now();
    SolverCache cache(options);
    SolveInfo info;
    const RowMatrix2d X = cache.factor_and_solve(A, B, "floor", info);
    benchmark::DoNotOptimize(X.data());
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_CholmodFloor(benchmark::State& state) {
    const Mesh& m = camel_disk(static_cast<int>(state.range(0)));
    for (auto _ : state) state.SetIterationTime(floor_seconds(m));
    state.counters["faces"] = m.num_faces();
}
BENCHMARK(BM_CholmodFloor)->DenseRange(0, 3)->Unit(benchmark::kSecond)->Iterations(1)->UseManualTime();

double median_of(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// The pipeline's solve time against one analyze + factorize + two-column solve of the same
// mesh's pinned cotangent Laplacian, in the same run; the ratio is the issue-6 target (<= 2.5).
// Two measures: the work (analyses + factorizations + solves of all stages, summed) and the
// wall time they hold the pipeline up (stage 1's analysis and factorization overlap stage 0;
// what stage 1 still waits for them counts).
// Three floors: one CHOLMOD factorization with the pipeline's settings on one core (the issue's),
// with CHOLMOD's default supernodes (`floor_default_s`), and split on both cores as the
// pipeline's large systems are (`floor_split_s`: the pipeline against its own factorization).
// Each number is the median of 5 runs (3 at 1.25M faces), after one run of each that is not
// counted: the first pipeline of a process starts its threads and allocator arenas, which put
// the 19.5K ratio at 2.82 in a run whose later runs gave 2.07.
void BM_SolveRatio(benchmark::State& state) {
    const Mesh& m = camel_disk(static_cast<int>(state.range(0)));
    SolverOptions split;
    split.split_min_rows = 0;
    std::vector<double> work, wall, floor, floor_default, floor_split;
    const int runs = state.range(0) < 3 ? 5 : 3;
    for (auto _ : state) {
        floor_seconds(m);
        Pipeline(m).run_all();
        for (int run = 0; run < runs; ++run) {
            floor.push_back(floor_seconds(m));
            floor_default.push_back(floor_seconds(m, one_core(false)));
            floor_split.push_back(floor_seconds(m, split));
            Pipeline p(m);
            if (!p.run_all()) state.SkipWithError("pipeline failed");
            double w = 0, t = 0;
            for (int k = 0; k < kNumStages; ++k) {
                const SolveInfo& s = p.record(Stage(k)).result.solve;
                w += s.analyze_seconds + s.factor_seconds + s.solve_seconds;
                t += s.solve_seconds + (s.factored_ahead ? s.waited_seconds : s.analyze_seconds + s.factor_seconds);
            }
            work.push_back(w);
            wall.push_back(t);
        }
    }
    const double f = median_of(floor), fd = median_of(floor_default), fs = median_of(floor_split);
    const double w = median_of(work), t = median_of(wall);
    state.counters["faces"] = m.num_faces();
    state.counters["floor_s"] = f;
    state.counters["floor_default_s"] = fd;
    state.counters["floor_split_s"] = fs;
    state.counters["solve_work_s"] = w;
    state.counters["solve_wall_s"] = t;
    state.counters["ratio_work"] = w / f;
    state.counters["ratio_wall"] = t / f;
    state.counters["ratio_wall_default"] = t / fd;
    state.counters["ratio_wall_split"] = t / fs;
}
BENCHMARK(BM_SolveRatio)->DenseRange(0, 3)->Unit(benchmark::kSecond)->Iterations(1);

// The whole `bfree param` process on the 1.25M-face camel disk (written to an OBJ first):
// wall seconds, and the peak RSS the report records.
void BM_CliMillionFaces(benchmark::State& state) {
    const Mesh& m = camel_disk(3);
    const std::string dir = std::filesystem::temp_directory_path().string();
    const std::string mesh = dir + "/bfree_bench_camel_1m.obj", report = dir + "/bfree_bench_report.json";
    {
        std::ofstream out(mesh);
        out.precision(17);
        for (int i = 0; i < m.num_vertices(); ++i) out << "v " << m.V(i, 0) << ' ' << m.V(i, 1) << ' ' << m.V(i, 2) << '\n';
        for (int f = 0; f < m.num_faces(); ++f)
            out << "f " << m.F(f, 0) + 1 << ' ' << m.F(f, 1) + 1 << ' ' << m.F(f, 2) + 1 << '\n';
    }
    double rss = 0;
    for (auto _ : state) {
        const std::string cmd = std::string(BFREE_CLI) + " param " + mesh + " -o " + dir + "/bfree_bench_out.obj --report " +
                                report + " > /dev/null";
        if (std::system(cmd.c_str()) != 0) state.SkipWithError("bfree param failed");
        std::ifstream in(report);
        rss = nlohmann::json::parse(in)["peak_rss_mb"].get<double>();
    }
    state.counters["faces"] = m.num_faces();
    state.counters["peak_rss_mb"] = rss;
}
BENCHMARK(BM_CliMillionFaces)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// A cut edit on the 78K-face camel: every stage recomputed (what the viewer does live).
void BM_CutEditRerun(benchmark::State& state) {
    const Mesh& m = camel_disk(1);
    Pipeline p(m);
    p.run_all();
    for (auto _ : state) {
        p.set_mesh(m);
        if (!p.run_all()) state.SkipWithError("pipeline failed");
    }
    state.counters["faces"] = m.num_faces();
}
BENCHMARK(BM_CutEditRerun)->Unit(benchmark::kMillisecond)->Iterations(3);

// The viewer's re-run after a cut edit near 50K faces: a CGAL disk Loop-subdivided, cut along a
// new path, every stage recomputed.
void cut_edit_rerun(benchmark::State& state, const char* file, int levels) {
    Mesh m = load(file);
    for (int k = 0; k < levels; ++k) m = loop_subdivide(m);
    const EdgeGraph graph(m);
    const EdgeList edges = polyline_edges({graph.shortest_path(0, m.num_vertices() / 2)});
    for (auto _ : state) {
        Pipeline p(cut_along_edges(m, edges).mesh);
        if (!p.run_all()) state.SkipWithError("pipeline failed");
    }
    state.counters["faces"] = m.num_faces();
}
// lion (a disk with 4 holes) subdivided once: 59K faces; head (2 holes) twice: 46.7K faces.
BENCHMARK_CAPTURE(cut_edit_rerun, lion_59K, "tests/data/lion.off", 1)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(cut_edit_rerun, head_47K, "tests/data/head.off", 2)->Unit(benchmark::kMillisecond)->Iterations(3);

// The repair's time is chaotic in its input: maps that differ at roundoff level flip
// near-zero triangles differently, and the rounds take another path (README "Valid layouts").
// So one run tells little; this repairs the fixed-qh map of a CGAL mesh 8 times, perturbed by
// 1e-12 of its size (the first run unperturbed), and prints the spread. Meshes from
// $BFREE_CGAL_MESHES (default /tmp/cgal/data/meshes, see tests/bench/repair_table.sh).
void repair_spread(benchmark::State& state, const char* name, bool cut) {
    const char* dir = std::getenv("BFREE_CGAL_MESHES");
    const std::string path = std::string(dir ? dir : "/tmp/cgal/data/meshes") + "/" + name + ".off";
    if (!std::filesystem::exists(path)) return state.SkipWithError(("no " + path).c_str());
    Mesh m = read_mesh(path).mesh;
    if (cut) m = cut_along_edges(m, auto_cut(m).edges).mesh;
    Pipeline p(m);
    p.run_to(Stage::FixedQH);
    const RowMatrix2d UV = p.record(Stage::FixedQH).result.UV;
    const double size = (UV.colwise().maxCoeff() - UV.colwise().minCoeff()).norm();
    std::vector<double> seconds;
    int invalid = 0, warned = 0;
    for (auto _ : state) {
        for (int run = 0; run < 8; ++run) {
            RowMatrix2d X = UV;
            std::mt19937 random(run);
            std::uniform_real_distribution<double> noise(-1e-12 * size, 1e-12 * size);
            if (run > 0)
                for (Eigen::Index i = 0; i < X.size(); ++i) X.data()[i] += noise(random);
            const StageResult r = repair_map(p.mesh(), X);
            seconds.push_back(r.seconds);
            invalid += r.metrics.flipped + r.metrics.degenerate + r.metrics.boundary_self_intersections > 0;
            warned += !r.diagnostics.warnings.empty();
        }
    }
    std::sort(seconds.begin(), seconds.end());
    state.counters["faces"] = m.num_faces();
    state.counters["min_s"] = seconds.front();
    state.counters["median_s"] = seconds[seconds.size() / 2];
    state.counters["mean_s"] = std::accumulate(seconds.begin(), seconds.end(), 0.0) / double(seconds.size());
    state.counters["max_s"] = seconds.back();
    state.counters["invalid"] = invalid;
    state.counters["warned"] = warned;
}
BENCHMARK_CAPTURE(repair_spread, man, "man", true)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(repair_spread, bull, "bull", true)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(repair_spread, elk, "elk", true)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(repair_spread, lion, "lion", false)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(repair_spread, mech_holes_shark, "mech-holes-shark", false)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(repair_spread, pig, "pig", false)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(repair_spread, head, "head", false)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(repair_spread, elephant_with_holes, "elephant-with-holes", true)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
