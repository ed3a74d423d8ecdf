#pragma once
// Where a mesh's faces and vertices came from in its file, so that messages about a defect point
// at the file: its line, or its face before triangulation.
#include <string>
#include <vector>

namespace bfree {

struct FileOrigin {
    std::vector<int> face_polygon;  // #F: the file's face (from 0) each triangle is part of
    std::vector<long> face_line;    // #F: its line, 0 where the format has none (binary, PLY)
    std::vector<long> vertex_line;  // #V or empty: the line defining each vertex

    // "line 9", "face 3 of the file (counting from 0; triangle 4 after triangulation)" or
    // "face 4 (counting from 0)" where nothing is known.
    std::string face(int f) const;
    std::string vertex(int v) const;  // "line 3" or "vertex 2 (counting from 0)"
    // How many of the file's faces `triangles` come from.
    int file_faces(const std::vector<int>& triangles) const;
};

}  // namespace bfree
