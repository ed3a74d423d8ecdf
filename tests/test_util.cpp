#include "tests/test_util.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <cmath>
#include <fstream>
#include <vector>
#include <sstream>

#include "core/cut/auto_cut.h"
#include "core/cut/cut_mesh.h"
#include "core/mesh/mesh_io.h"
#include "core/mesh/shapes.h"

namespace bfree::test {

std::string data_path(const std::string& name) { return std::string(BFREE_SOURCE_DIR) + "/tests/data/" + name; }
std::string asset_path(const std::string& name) { return std::string(BFREE_SOURCE_DIR) + "/assets/" + name; }

std::string temp_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // Under the build tree, so runs from different build directories never collide.
    std::string dir = (std::filesystem::path(BFREE_TEST_TMP) /
                       (std::string(info->test_suite_name()) + "." + info->name())).string();
    static std::string last_wiped;  // wipe once per test, so helpers can share the directory
    if (last_wiped != dir) {
        std::filesystem::remove_all(dir);
        last_wiped = dir;
    }
    std::filesystem::create_directories(dir);
    return dir;
}

static std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

CliResult run_cli(const std::string& args) {
    const std::string dir = temp_dir() + "_cli";
    std::filesystem::create_directories(dir);
    const std::string cmd = std::string(BFREE_CLI) + " " + args + " >" + dir + "/out 2>" + dir + "/err";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir + "/out"), slurp(dir + "/err")};
}

}  // namespace bfree::test

namespace bfree::test {

std::string write_obj(const std::string& path, const Mesh& mesh) {
    std::ofstream out(path);
    out.precision(17);
    for (int i = 0; i < mesh.num_vertices(); ++i) out << "v " << mesh.V(i, 0) << " " << mesh.V(i, 1) << " " << mesh.V(i, 2) << "\n";
    for (int f = 0; f < mesh.num_faces(); ++f) out << "f " << mesh.F(f, 0) + 1 << " " << mesh.F(f, 1) + 1 << " " << mesh.F(f, 2) + 1 << "\n";
    return path;
}

Mesh holed_plane(int n, int step, double wave) {
    Mesh mesh;
    mesh.V.resize((n + 1) * (n + 1), 3);
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            mesh.V.row(j * (n + 1) + i) << double(i) / n, double(j) / n, wave * std::sin(3.0 * i / n) * std::cos(2.0 * j / n);
    std::vector<Eigen::RowVector3i> faces;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            if (i >= 1 && i < n - 1 && j >= 1 && j < n - 1 && i % step == 1 && j % step == 1) continue;
            const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = a + n + 2;
            faces.emplace_back(a, b, d);
            faces.emplace_back(a, d, c);
        }
    mesh.F.resize(Eigen::Index(faces.size()), 3);
    for (size_t f = 0; f < faces.size(); ++f) mesh.F.row(Eigen::Index(f)) = faces[f];
    return mesh;
}

std::string write_text(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

std::string read_text(const std::string& path) { return slurp(path); }

Mesh finned_grid() {
    Mesh m = grid(2, 2);
    const int n = int(m.V.rows()), nf = int(m.F.rows());
    m.V.conservativeResize(n + 2, 3);
    m.V.row(n) << 0.5, 0.0, 1.0;
    m.V.row(n + 1) << 0.5, -1.0, 0.0;
    m.F.conservativeResize(nf + 2, 3);
    m.F.row(nf) << 1, 0, n;
    m.F.row(nf + 1) << 1, 0, n + 1;
    return m;
}

const Mesh& camel_disk() {
    static const Mesh m = [] {
        const Mesh closed = read_mesh(data_path("camel.off")).mesh;
        return cut_along_edges(closed, auto_cut(closed).edges).mesh;
    }();
    return m;
}

SparseMatrix pinned_laplacian(const Mesh& m) {
    const SparseMatrix L = cotan_laplacian(m);
    SparseMatrix A = L.bottomRightCorner(L.rows() - 1, L.cols() - 1);
    A.makeCompressed();
    return A;
}

}  // namespace bfree::test
