#include <gtest/gtest.h>

#include <omp.h>

#include <thread>

#include "core/mesh/loop_subdivide.h"
#include "core/solve/cholmod_settings.h"
#include "core/solve/serial_openmp.h"
#include "tests/test_util.h"

using namespace bfree;

namespace {

struct RegionSeen {
    int level = -1, threads = -1;
    std::thread::id thread;
};

RegionSeen open_region() {
    RegionSeen seen;
#pragma omp parallel num_threads(2)
    {
#pragma omp master
        {
            seen.level = omp_get_level();
            seen.threads = omp_get_num_threads();
            seen.thread = std::this_thread::get_id();
        }
    }
    return seen;
}

}  // namespace

// Inside the scope a region's body is a plain call on this thread (no team: level 0); outside
// it libgomp forks as asked, and the scope's exit restores the nesting setting.
TEST(SerialOpenMP, RegionsRunInlineOnlyInsideTheScope) {
    const int levels = omp_get_max_active_levels();
    {
        const SerialOpenMP serial;
        const RegionSeen inside = open_region();
        EXPECT_EQ(inside.level, 0);
        EXPECT_EQ(inside.threads, 1);
        EXPECT_EQ(inside.thread, std::this_thread::get_id());
    }
    EXPECT_EQ(omp_get_max_active_levels(), levels);
    const RegionSeen outside = open_region();
    EXPECT_EQ(outside.level, 1);
    EXPECT_EQ(outside.threads, 2);
}

// CHOLMOD's supernodal factorization run inline gives the bits of the one libgomp runs.
TEST(SerialOpenMP, CholmodFactorGivesTheSameBits) {
    const SparseMatrix A = test::pinned_laplacian(loop_subdivide(test::camel_disk()));
    const Eigen::MatrixXd B = Eigen::MatrixXd::Random(A.rows(), 2);
    const auto solve = [&] {
        Cholmod chol;
        chol.compute(A);
        EXPECT_EQ(chol.info(), Eigen::Success);
        return Eigen::MatrixXd(chol.solve(B));
    };
    Eigen::MatrixXd inline_x;
    {
        const SerialOpenMP serial;
        inline_x = solve();
    }
    const Eigen::MatrixXd teams_x = solve();
    EXPECT_EQ((inline_x - teams_x).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_LT((A * inline_x - B).norm() / B.norm(), 1e-10);
}
