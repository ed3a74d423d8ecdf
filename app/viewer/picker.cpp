#include "app/viewer/picker.h"

#include <algorithm>
#include <limits>

namespace bfree::viewer {
namespace {

constexpr int kLeafSize = 4;

bool hit_box(const glm::vec3& lo, const glm::vec3& hi, const glm::vec3& o, const glm::vec3& inv_d, float t_max) {
    const glm::vec3 a = (lo - o) * inv_d, b = (hi - o) * inv_d;
    const glm::vec3 t0 = glm::min(a, b), t1 = glm::max(a, b);
    const float enter = std::max(std::max(t0.x, t0.y), std::max(t0.z, 0.0f));
    const float leave = std::min(std::min(t1.x, t1.y), std::min(t1.z, t_max));
    return enter <= leave;
}

}  // namespace

Picker::Picker(const Mesh& mesh, const DisplayFrame& frame) {
    V_.resize(mesh.num_vertices());
    for (int v = 0; v < mesh.num_vertices(); ++v) V_[v] = frame.point(mesh.V, v);
    F_.resize(mesh.num_faces());
    centroid_.resize(mesh.num_faces());
    order_.resize(mesh.num_faces());
    for (int f = 0; f < mesh.num_faces(); ++f) {
        F_[f] = glm::ivec3(mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2));
        centroid_[f] = (V_[F_[f].x] + V_[F_[f].y] + V_[F_[f].z]) / 3.0f;
        order_[f] = f;
    }
    nodes_.reserve(2 * mesh.num_faces() / kLeafSize + 2);
    if (!F_.empty()) build(0, int(F_.size()));
}

int Picker::build(int first, int count) {
    Node node;
    node.lo = glm::vec3(std::numeric_limits<float>::max());
    node.hi = -node.lo;
    for (int i = first; i < first + count; ++i) {
        const glm::ivec3& f = F_[order_[i]];
        for (int c = 0; c < 3; ++c) {
            node.lo = glm::min(node.lo, V_[f[c]]);
            node.hi = glm::max(node.hi, V_[f[c]]);
        }
    }
    const int index = int(nodes_.size());
    nodes_.push_back(node);
    if (count <= kLeafSize) {
        nodes_[index].first = first;
        nodes_[index].count = count;
        return index;
    }
    // Median split along the longest axis of the box.
    const glm::vec3 ext = node.hi - node.lo;
    const int axis = ext.x > ext.y ? (ext.x > ext.z ? 0 : 2) : (ext.y > ext.z ? 1 : 2);
    const int mid = first + count / 2;
    std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                     [&](int a, int b) { return centroid_[a][axis] < centroid_[b][axis]; });
    const int left = build(first, mid - first);
    const int right = build(mid, first + count - mid);
    nodes_[index].left = left;
    nodes_[index].right = right;
    return index;
}

bool Picker::hit_triangle(int f, const glm::vec3& o, const glm::vec3& d, float& t) const {
    const glm::vec3& a = V_[F_[f].x];
    const glm::vec3 e1 = V_[F_[f].y] - a, e2 = V_[F_[f].z] - a;
    const glm::vec3 p = glm::cross(d, e2);
    const float det = glm::dot(e1, p);
    if (std::abs(det) < 1e-20f) return false;
    const float inv = 1.0f / det;
    const glm::vec3 s = o - a;
    const float u = glm::dot(s, p) * inv;
    if (u < 0.0f || u > 1.0f) return false;
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(d, q) * inv;
    if (v < 0.0f || u + v > 1.0f) return false;
    t = glm::dot(e2, q) * inv;
    return t > 0.0f;
}

std::optional<PickHit> Picker::pick(const glm::vec3& o, const glm::vec3& d) const {
    if (nodes_.empty()) return std::nullopt;
    const glm::vec3 inv_d = 1.0f / d;
    PickHit best;
    best.t = std::numeric_limits<float>::max();
    std::vector<int> stack = {0};
    while (!stack.empty()) {
        const Node& n = nodes_[stack.back()];
        stack.pop_back();
        if (!hit_box(n.lo, n.hi, o, inv_d, best.t)) continue;
        if (n.count == 0) {
            stack.push_back(n.left);
            stack.push_back(n.right);
            continue;
        }
        for (int i = n.first; i < n.first + n.count; ++i) {
            float t = 0;
            if (hit_triangle(order_[i], o, d, t) && t < best.t) {
                best.t = t;
                best.face = order_[i];
            }
        }
    }
    if (best.face < 0) return std::nullopt;
    const glm::vec3 p = o + d * best.t;
    float nearest = std::numeric_limits<float>::max();
    for (int c = 0; c < 3; ++c) {
        const float dist = glm::distance(p, V_[F_[best.face][c]]);
        if (dist < nearest) {
            nearest = dist;
            best.vertex = F_[best.face][c];
        }
    }
    return best;
}

}  // namespace bfree::viewer
