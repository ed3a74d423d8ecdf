// Ray picking of the viewer's cut tool on a 1.2M-face mesh: the BVH finds exactly the face a
// brute-force search finds, and rays aimed at faces hit them.
#include <gtest/gtest.h>

#include <chrono>
#include <random>

#include "app/viewer/picker.h"
#include "core/mesh/loop_subdivide.h"
#include "core/mesh/mesh_io.h"

using namespace bfree;

namespace {

glm::vec3 row(const RowMatrix3d& V, int i) { return glm::vec3(V(i, 0), V(i, 1), V(i, 2)); }

// Nearest face hit by brute force (Moller-Trumbore, double precision).
int brute_force_pick(const Mesh& m, const glm::dvec3& o, const glm::dvec3& d) {
    int best = -1;
    double best_t = 1e300;
    for (int f = 0; f < m.num_faces(); ++f) {
        const glm::dvec3 a(row(m.V, m.F(f, 0))), b(row(m.V, m.F(f, 1))), c(row(m.V, m.F(f, 2)));
        const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(d, e2);
        const double det = glm::dot(e1, p);
        if (std::abs(det) < 1e-300) continue;
        const glm::dvec3 s = o - a;
        const double u = glm::dot(s, p) / det;
        const glm::dvec3 q = glm::cross(s, e1);
        const double v = glm::dot(d, q) / det, t = glm::dot(e2, q) / det;
        if (u >= 0 && v >= 0 && u + v <= 1 && t > 0 && t < best_t) {
            best_t = t;
            best = f;
        }
    }
    return best;
}

}  // namespace

TEST(Picker, AccurateOnAMillionFaces) {
    const Mesh m = loop_subdivide(loop_subdivide(read_mesh(std::string(BFREE_SOURCE_DIR) + "/assets/bunny.off").mesh));
    ASSERT_GT(m.num_faces(), 1000000);
    const viewer::Picker picker(m);
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> face(0, m.num_faces() - 1);
    const double diag = bounding_diagonal(m);
    int hits = 0, tries = 2000;
    double seconds = 0;
    for (int k = 0; k < tries; ++k) {
        // From just outside a face, straight back at its centroid.
        const int f = face(rng);
        const glm::vec3 a = row(m.V, m.F(f, 0)), b = row(m.V, m.F(f, 1)), c = row(m.V, m.F(f, 2));
        const glm::vec3 centroid = (a + b + c) / 3.0f, n = glm::normalize(glm::cross(b - a, c - a));
        const glm::vec3 origin = centroid + n * float(1e-4 * diag);
        const auto t0 = std::chrono::steady_clock::now();
        const auto hit = picker.pick(origin, -n);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ASSERT_TRUE(hit.has_value());
        hits += hit->face == f;
        if (k < 10) {  // the BVH agrees with a search over every face
            EXPECT_EQ(hit->face, brute_force_pick(m, glm::dvec3(origin), glm::dvec3(-n)));
            EXPECT_TRUE(hit->vertex == m.F(hit->face, 0) || hit->vertex == m.F(hit->face, 1) ||
                        hit->vertex == m.F(hit->face, 2));
        }
    }
    EXPECT_GE(hits, tries * 999 / 1000);
    RecordProperty("mean_pick_microseconds", int(1e6 * seconds / tries));
    std::cout << "mean pick " << 1e6 * seconds / tries << " us over " << tries << " rays, " << hits << " exact\n";
}
