#include "core/mesh/file_origin.h"

#include <algorithm>

namespace bfree {

std::string FileOrigin::face(int f) const {
    const bool known = f >= 0 && f < int(face_polygon.size());
    if (known && f < int(face_line.size()) && face_line[f] > 0) return "line " + std::to_string(face_line[f]);
    if (known && face_polygon[f] != f)
        return "face " + std::to_string(face_polygon[f]) + " of the file (counting from 0; triangle " + std::to_string(f) +
               " after triangulation)";
    return "face " + std::to_string(f) + " (counting from 0)";
}

std::string FileOrigin::vertex(int v) const {
    if (v >= 0 && v < int(vertex_line.size()) && vertex_line[v] > 0) return "line " + std::to_string(vertex_line[v]);
    return "vertex " + std::to_string(v) + " (counting from 0)";
}

int FileOrigin::file_faces(const std::vector<int>& triangles) const {
    if (face_polygon.empty()) return int(triangles.size());
    std::vector<int> polygons;
    for (int f : triangles) polygons.push_back(f >= 0 && f < int(face_polygon.size()) ? face_polygon[f] : f);
    std::sort(polygons.begin(), polygons.end());
    return int(std::unique(polygons.begin(), polygons.end()) - polygons.begin());
}

}  // namespace bfree
