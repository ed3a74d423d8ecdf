#include "app/viewer/scene.h"

#include <algorithm>

#include "core/mesh/topology.h"

namespace bfree::viewer {
namespace {

constexpr glm::vec3 kBoundaryColor(1.0f, 0.92f, 0.25f);
constexpr glm::vec3 kPickColor(1.0f, 0.2f, 0.1f);
constexpr glm::vec3 kPreviewColor(0.35f, 1.0f, 0.2f);  // stands out on both checker colours

// Area-weighted vertex normals of the original mesh, so shading is smooth across seams.
std::vector<glm::vec3> vertex_normals(const Mesh& mesh, const DisplayFrame& frame) {
    std::vector<glm::vec3> n(mesh.num_vertices(), glm::vec3(0));
    for (int f = 0; f < mesh.num_faces(); ++f) {
        const glm::vec3 a = frame.point(mesh.V, mesh.F(f, 0)), b = frame.point(mesh.V, mesh.F(f, 1)),
                        c = frame.point(mesh.V, mesh.F(f, 2));
        const glm::vec3 fn = glm::cross(b - a, c - a);
        for (int k = 0; k < 3; ++k) n[mesh.F(f, k)] += fn;
    }
    for (auto& v : n) v = glm::length(v) > 0 ? glm::normalize(v) : glm::vec3(0, 0, 1);
    return n;
}

void add_segment(std::vector<render::ColoredVertex>& out, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    out.push_back({a, c});
    out.push_back({b, c});
}

// Faces of the stage's map that make it invalid, each once.
std::vector<int> fault_faces(const Document& doc, int stage) {
    const FaceDistortion& d = doc.distortion[stage];
    std::vector<char> fault(d.flipped.size(), 0);
    for (size_t f = 0; f < fault.size(); ++f) fault[f] = d.flipped[f] || d.degenerate[f];
    for (const auto& [a, b] : doc.records[stage].result.diagnostics.boundary_crossings)
        for (int f : {a, b})
            if (f >= 0 && f < int(fault.size())) fault[f] = 1;
    std::vector<int> faces;
    for (size_t f = 0; f < fault.size(); ++f)
        if (fault[f]) faces.push_back(int(f));
    return faces;
}

}  // namespace

void Scene::init() {
    surface_.load("surface");
    line_.load("line");
    glEnable(GL_PROGRAM_POINT_SIZE);
    for (int k = 0; k < kNumStages; ++k) {
        stage_mesh_[k] = std::make_unique<render::GpuMesh>();
        uv_lines_[k] = std::make_unique<render::LineBatch>();
        uv_boundary_[k] = std::make_unique<render::LineBatch>();
        faults_[k] = {std::make_unique<render::LineBatch>(), std::make_unique<render::LineBatch>(),
                      std::make_unique<render::LineBatch>()};
    }
    original_ = std::make_unique<render::GpuMesh>();
    seams_ = std::make_unique<render::LineBatch>();
    boundary_ = std::make_unique<render::LineBatch>();
    picks_ = std::make_unique<render::LineBatch>();
    preview_ = std::make_unique<render::LineBatch>();
}

void Scene::sync(const Document& doc, const ViewState& view, const HeatmapRanges& ranges) {
    // A new document counts its revisions from 0 again: its own could equal the last one's, which
    // had left pig's stages and hole outlines drawn on lion after `open`.
    const bool new_document = doc.generation != original_generation_;
    if (new_document) {
        upload_original(doc);
        color_key_.fill(ColorKey{});
    }
    if (new_document || doc.result_revision != result_revision_) {
        upload_stages(doc);
        upload_uv_lines(doc);
        upload_fault_marks(doc);
    }
    if (new_document || doc.cut_revision != cut_revision_) {
        upload_cut_overlay(doc);
        upload_uv_lines(doc);
    }
    result_revision_ = doc.result_revision;
    cut_revision_ = doc.cut_revision;
    for (int k = 0; k < kNumStages; ++k) {
        if (!stage_ready_[k]) continue;
        const ValueRange r = view.color == ColorMode::Checker ? ValueRange{} : shown_range(view, ranges, Stage(k));
        const ColorKey key{doc.result_revision, view.color, r.lo, r.hi};
        if (key == color_key_[k]) continue;
        stage_mesh_[k]->upload_colors(face_rgba(doc, Stage(k), view.color, r));
        color_key_[k] = key;
    }
}

// Mean length of the faces' edges, positions by `at` (each interior edge counted twice).
template <class At>
float mean_edge_length(const RowMatrix3i& F, At at) {
    double sum = 0;
    for (int f = 0; f < F.rows(); ++f)
        for (int c = 0; c < 3; ++c) sum += glm::length(at(F(f, c)) - at(F(f, (c + 1) % 3)));
    return F.rows() > 0 ? float(sum / (3.0 * F.rows())) : 0.0f;
}

// The loaded mesh and its bounding box (the 3D cameras' fit).
void Scene::upload_original(const Document& doc) {
    const Mesh& mesh = doc.mesh;
    normals_ = vertex_normals(mesh, doc.frame);
    const std::vector<glm::vec3>& normals = normals_;
    glm::vec3 lo(1e30f), hi(-1e30f);
    std::vector<render::MeshVertex> vertices(mesh.num_vertices());
    const std::vector<char> used = referenced_vertices(mesh);  // the box of what is drawn
    for (int v = 0; v < mesh.num_vertices(); ++v) {
        vertices[v] = {doc.frame.point(mesh.V, v), normals[v], glm::vec2(0)};
        if (!used[size_t(v)]) continue;
        lo = glm::min(lo, vertices[v].position);
        hi = glm::max(hi, vertices[v].position);
    }
    center_ = (lo + hi) * 0.5f;
    extent_ = hi - lo;
    // A sample of the vertices with the box's six extremes, so that no view cuts the shape off.
    fit_points_.clear();
    const int every = std::max(1, mesh.num_vertices() / 4096);  // a fit costs microseconds, not the mesh
    for (int v = 0; v < mesh.num_vertices(); v += every)
        if (used[size_t(v)]) fit_points_.push_back(vertices[v].position);
    for (int axis = 0; axis < 3; ++axis)
        for (const float bound : {lo[axis], hi[axis]})
            for (int v = 0; v < mesh.num_vertices(); ++v)
                if (used[size_t(v)] && vertices[v].position[axis] == bound) {
                    fit_points_.push_back(vertices[v].position);
                    break;
                }
    edge_3d_ = mean_edge_length(mesh.F, [&](int v) { return vertices[v].position; });
    radius_ = std::max(glm::length(hi - lo) * 0.5f, 1e-6f);
    std::vector<unsigned> triangles(size_t(mesh.num_faces()) * 3);
    for (int f = 0; f < mesh.num_faces(); ++f)
        for (int c = 0; c < 3; ++c) triangles[size_t(f) * 3 + c] = unsigned(mesh.F(f, c));
    original_->upload(vertices, triangles);
    original_->upload_colors(std::vector<glm::vec4>(size_t(mesh.num_faces()), glm::vec4(0)));
    original_generation_ = doc.generation;
}

void Scene::upload_stages(const Document& doc) {
    const Mesh& disk = doc.disk.mesh;
    const std::vector<glm::vec3>& normals = normals_;  // of the loaded mesh (upload_original)
    std::vector<unsigned> triangles(size_t(disk.num_faces()) * 3);
    const std::vector<char> used = referenced_vertices(disk);
    for (int f = 0; f < disk.num_faces(); ++f)
        for (int c = 0; c < 3; ++c) triangles[size_t(f) * 3 + c] = unsigned(disk.F(f, c));
    for (int k = 0; k < kNumStages; ++k) {
        const StageRecord& rec = doc.records[k];
        stage_ready_[k] = rec.state == StageState::Done && rec.result.UV.rows() == disk.num_vertices();
        color_key_[k] = ColorKey{};
        if (!stage_ready_[k]) continue;
        const RowMatrix2d& UV = rec.result.UV;
        // A file's map may have vt that no face uses (as 3D vertices, upload_original): left out.
        uv_frame_[k] = display_frame(UV, used);
        std::vector<render::MeshVertex> vertices(disk.num_vertices());
        glm::vec2 uv_lo(1e30f), uv_hi(-1e30f);
        for (int v = 0; v < disk.num_vertices(); ++v) {
            const glm::vec2 uv = uv_frame_[k].uv(UV, v);
            vertices[v] = {doc.frame.point(disk.V, v), normals[doc.disk.to_original[v]], uv};
            if (!used[size_t(v)]) continue;
            uv_lo = glm::min(uv_lo, uv);
            uv_hi = glm::max(uv_hi, uv);
        }
        uv_lo_[k] = uv_lo;
        uv_hi_[k] = uv_hi;
        uv_edge_[k] = mean_edge_length(disk.F, [&](int v) { return glm::vec3(vertices[v].uv, 0.0f); });
        stage_mesh_[k]->upload(vertices, triangles);
    }
}

void Scene::upload_cut_overlay(const Document& doc) {
    std::vector<render::ColoredVertex> seams, boundary, picks;
    const EdgeList& E = doc.seams.edges();
    for (int e = 0; e < E.rows(); ++e)
        add_segment(seams, doc.frame.point(doc.mesh.V, E(e, 0)), doc.frame.point(doc.mesh.V, E(e, 1)),
                    render::seam_color(doc.seams.edge_chain(e)));
    for (const auto& loop : boundary_loops(doc.mesh.F, doc.mesh.num_vertices()))
        for (size_t i = 0; i < loop.size(); ++i)
            add_segment(boundary, doc.frame.point(doc.mesh.V, loop[i]), doc.frame.point(doc.mesh.V, loop[(i + 1) % loop.size()]), kBoundaryColor);
    for (int v : doc.cut.picks()) picks.push_back({doc.frame.point(doc.mesh.V, v), kPickColor});
    seams_->upload(seams);
    boundary_->upload(boundary);
    picks_->upload(picks);
}

void Scene::upload_uv_lines(const Document& doc) {
    const Mesh& disk = doc.disk.mesh;
    const auto loops = boundary_loops(disk.F, disk.num_vertices());
    for (int k = 0; k < kNumStages; ++k) {
        if (!stage_ready_[k]) continue;
        const RowMatrix2d& UV = doc.records[k].result.UV;
        std::vector<render::ColoredVertex> seams, boundary;
        for (const auto& loop : loops) {
            for (size_t i = 0; i < loop.size(); ++i) {
                const int a = loop[i], b = loop[(i + 1) % loop.size()];
                const int chain = doc.disk.to_original.empty()
                                      ? -1
                                      : doc.seams.chain_of(doc.disk.to_original[a], doc.disk.to_original[b]);
                const glm::vec3 pa(uv_frame_[k].uv(UV, a), 0), pb(uv_frame_[k].uv(UV, b), 0);
                if (chain >= 0) add_segment(seams, pa, pb, render::seam_color(chain));
                else add_segment(boundary, pa, pb, kBoundaryColor);
            }
        }
        uv_lines_[k]->upload(seams);
        uv_boundary_[k]->upload(boundary);
    }
}

// Below this share of the layout's (or the mesh's) diagonal a face is a speck on screen, and
// gets a dot; larger faulty faces show by their fill and outline.
constexpr float kSpeck = 0.004f;

void Scene::upload_fault_marks(const Document& doc) {
    const Mesh& disk = doc.disk.mesh;
    for (int k = 0; k < kNumStages; ++k) {
        std::vector<render::ColoredVertex> outlines, uv_dots, dots_3d;
        if (stage_ready_[k] && int(doc.distortion[k].flipped.size()) == disk.num_faces()) {
            const RowMatrix2d& UV = doc.records[k].result.UV;
            const float uv_speck = kSpeck * glm::length(uv_hi_[k] - uv_lo_[k]), speck_3d = kSpeck * 2.0f * radius_;
            for (int f : fault_faces(doc, k)) {
                glm::vec3 uv[3], p[3];
                for (int c = 0; c < 3; ++c) {
                    const int v = disk.F(f, c);
                    uv[c] = glm::vec3(uv_frame_[k].uv(UV, v), 0);
                    p[c] = doc.frame.point(disk.V, v);
                }
                for (int c = 0; c < 3; ++c) add_segment(outlines, uv[c], uv[(c + 1) % 3], render::kFlipColor);
                auto longest = [](const glm::vec3* q) {
                    return std::max({glm::length(q[1] - q[0]), glm::length(q[2] - q[1]), glm::length(q[0] - q[2])});
                };
                if (longest(uv) < uv_speck) uv_dots.push_back({(uv[0] + uv[1] + uv[2]) / 3.0f, render::kFlipColor});
                if (longest(p) < speck_3d) dots_3d.push_back({(p[0] + p[1] + p[2]) / 3.0f, render::kFlipColor});
            }
        }
        faults_[k].uv_outlines->upload(outlines);
        faults_[k].uv_dots->upload(uv_dots);
        faults_[k].dots_3d->upload(dots_3d);
    }
}

// Dashed, so that the path under the mouse reads as not yet part of the cut (solid, it had
// looked like a committed path in one of the seams' colours).
void Scene::set_preview(const Document& doc, const std::vector<int>& path) {
    std::vector<render::ColoredVertex> lines;
    constexpr double kDash = 0.012;  // of the model's size (the display frame's unit)
    double along = 0.0;               // distance walked along the path
    for (size_t i = 1; i < path.size(); ++i) {
        const glm::vec3 a = doc.frame.point(doc.mesh.V, path[i - 1]), b = doc.frame.point(doc.mesh.V, path[i]);
        const double length = glm::length(b - a);
        for (double s = 0.0; s < length;) {
            const long dash = long(along / kDash);
            // To the end of this dash or gap, at least a thousandth of one further (no stall).
            const double next = std::min(length, s + std::max(double(dash + 1) * kDash - along, 1e-3 * kDash));
            if (dash % 2 == 0)
                add_segment(lines, glm::mix(a, b, float(s / length)), glm::mix(a, b, float(next / length)), kPreviewColor);
            along += next - s;
            s = next;
        }
    }
    preview_->upload(lines);
}

void Scene::fit(PaneState& pane, bool colorbar) const {
    const int k = int(pane.stage);
    if (original_generation_ < 0) return;  // no mesh yet
    const float aspect = pane.rect.h > 0 ? pane.rect.w / pane.rect.h : 1.0f;
    // Mesh and layout go between the header (top: 58 px, or below a header of three lines, as in
    // a 960-pixel window's panes, where the layouts' tops had been under it) and the colorbar or
    // the pane's edge (bottom), not centred with the larger margin on both sides: at 1024x640
    // the colorbar had covered the layouts' bottoms and a third of the 3D bunny.
    const float top = std::max(58.0f, pane.header_bottom + 2.0f);
    const float bottom = !colorbar ? 12.0f : compact_pane(pane.rect) ? 30.0f : 76.0f;
    const float h = std::max(pane.rect.h, 1.0f);
    const float fill = std::clamp(0.96f * (h - top - bottom) / h, 0.3f, 0.92f), shift = (bottom - top) / h;
    if (pane.face_pending) pane.camera3d.face_broad_side(extent_);
    if (pane.fit_pending) pane.camera3d.fit(center_, extent_, aspect, fill, 0.92f, shift, fit_points_), pane.moved3d = false;
    pane.fit_pending = pane.face_pending = false;
    if (!stage_ready_[k]) return;  // the UV fit stays pending until the stage has results
    pane.camera2d.fit(uv_lo_[k], uv_hi_[k], aspect, fill, 0.92f, shift);
    pane.fit_uv_pending = pane.moved_uv = false;
}

void Scene::draw_surface(const PaneState& pane, const ViewState& view, const glm::mat4& mvp, const glm::mat4& mv,
                         int width) const {
    const int k = int(pane.stage);
    const glm::vec2 extent = uv_hi_[k] - uv_lo_[k];
    surface_.use();
    surface_.set("mvp", mvp);
    surface_.set("model_view", mv);
    surface_.set("uv_mode", pane.view == PaneView::UV ? 1 : 0);
    surface_.set("use_checker", view.color == ColorMode::Checker ? 1 : 0);
    surface_.set("checker_style", view.checker_style);
    surface_.set("checker_freq", view.checker_cells / std::max(std::max(extent.x, extent.y), 1e-9f));
    surface_.set("checker_origin", uv_lo_[k]);
    surface_.set("flat_shading", view.flat_shading ? 1 : 0);
    surface_.set("checker_light", glm::vec3(0.93f, 0.92f, 0.88f));
    surface_.set("checker_dark", glm::vec3(0.22f, 0.36f, 0.62f));
    surface_.set("face_colors", 0);
    surface_.set("solid", 0);
    // The wireframe pass draws edges as lines; the fill is pushed back so they win the depth test.
    if (view.wireframe) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 1.0f);
    }
    stage_mesh_[k]->draw(0);
    if (!view.wireframe) return;
    glDisable(GL_POLYGON_OFFSET_FILL);
    surface_.set("solid", 1);
    surface_.set("solid_color", glm::vec3(0.1f, 0.1f, 0.12f));
    surface_.set("solid_alpha", wire_alpha(pane, mvp, mv, width));
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    stage_mesh_[k]->draw(0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_BLEND);
}

// The wireframe's opacity from how far apart its edges are on screen: a mean edge projected
// through the pane's camera at the model's centre. Under 1.5 px apart the wire is nearly gone
// (the 75K-face bunny's had painted it black at the default zoom), from 6 px on it is opaque.
float Scene::wire_alpha(const PaneState& pane, const glm::mat4& mvp, const glm::mat4& mv, int width) const {
    const int k = int(pane.stage);
    const bool uv = pane.view == PaneView::UV;
    const glm::vec3 c = uv ? glm::vec3(0.5f * (uv_lo_[k] + uv_hi_[k]), 0.0f) : center_;
    // Along the screen's x axis: in 3D the view's first row, in UV the map's own x.
    const glm::vec3 across = uv ? glm::vec3(1, 0, 0) : glm::vec3(mv[0][0], mv[1][0], mv[2][0]);
    const glm::vec4 a = mvp * glm::vec4(c, 1.0f), b = mvp * glm::vec4(c + (uv ? uv_edge_[k] : edge_3d_) * across, 1.0f);
    if (!(a.w > 0.0f) || !(b.w > 0.0f)) return 1.0f;
    const float pixels = 0.5f * float(width) * glm::length(glm::vec2(b) / b.w - glm::vec2(a) / a.w);
    return std::clamp((pixels - 1.5f) / 4.5f, 0.08f, 1.0f);
}

void Scene::draw_original(const ViewState& view, const glm::mat4& mvp, const glm::mat4& mv) const {
    surface_.use();
    surface_.set("mvp", mvp);
    surface_.set("model_view", mv);
    surface_.set("uv_mode", 0);
    surface_.set("flat_shading", view.flat_shading ? 1 : 0);
    surface_.set("face_colors", 0);
    surface_.set("solid", 2);
    surface_.set("solid_color", glm::vec3(0.72f, 0.73f, 0.76f));
    original_->draw(0);
}

void Scene::draw_pane(const ViewState& view, const PaneState& pane, int framebuffer_height, float pixel_scale) const {
    // Straight into the back buffer: per-pane offscreen caches were tried and are 2-3x slower
    // on llvmpipe (every framebuffer switch is a sync point).
    const int x = int(pane.rect.x * pixel_scale), w = int(pane.rect.w * pixel_scale);
    const int h = int(pane.rect.h * pixel_scale);
    const int y = framebuffer_height - int((pane.rect.y + pane.rect.h) * pixel_scale);
    if (w <= 0 || h <= 0) return;
    glViewport(x, y, w, h);
    glScissor(x, y, w, h);
    glEnable(GL_SCISSOR_TEST);
    render_pane(view, pane, w, h, pixel_scale);
    glDisable(GL_SCISSOR_TEST);
}

void Scene::render_pane(const ViewState& view, const PaneState& pane, int w, int h, float pixel_scale) const {
    glClearColor(0.13f, 0.14f, 0.16f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const bool ready = stage_ready_[int(pane.stage)], uv = pane.view == PaneView::UV;
    if (!ready && (uv || original_generation_ < 0)) return;
    const float aspect = float(w) / float(h);
    const glm::mat4 mv = uv ? glm::mat4(1) : pane.camera3d.view();
    const glm::mat4 mvp = uv ? pane.camera2d.matrix(aspect) : pane.camera3d.projection(aspect) * mv;
    glEnable(GL_DEPTH_TEST);
    if (ready) draw_surface(pane, view, mvp, mv, w);
    else draw_original(view, mvp, mv);
    line_.use();
    line_.set("mvp", mvp);
    line_.set("round_points", 0);
    line_.set("depth_bias", uv ? 0.0f : 0.003f);
    line_.set("point_size", 1.0f);
    if (uv) glDisable(GL_DEPTH_TEST);
    glLineWidth(std::max(2.0f * pixel_scale, 1.0f));
    // The mesh's own boundary: yellow, but white over viridis (QC, angle), whose top is yellow.
    const bool viridis = view.color == ColorMode::QC || view.color == ColorMode::Angle;
    line_.set("use_override", viridis ? 1 : 0);
    line_.set("override_color", glm::vec3(1.0f));
    (uv ? uv_boundary_[int(pane.stage)] : boundary_)->draw(GL_LINES);
    // Seams keep their chain colours over the checker (each seam's two UV sides match its 3D
    // chain); over a heatmap they would read as values (a yellow seam as QC's top), so there
    // they are all white (viridis) or, over the area map (white in its middle), near black on the
    // surface and light grey in a layout, whose outline they are (near black had vanished on
    // the dark background).
    line_.set("use_override", view.color == ColorMode::Checker ? 0 : 1);
    line_.set("override_color", viridis ? glm::vec3(1.0f) : uv ? glm::vec3(0.78f) : glm::vec3(0.08f));
    if (uv) uv_lines_[int(pane.stage)]->draw(GL_LINES);
    line_.set("use_override", 0);
    // Fault outlines over the boundary and seam lines (faults sit on collapsed holes' loops) but
    // half as wide, so that those keep their colours beside them.
    if (ready && uv && view.mark_faults) draw_fault_outlines(pane, pixel_scale);
    if (!uv && view.show_seams) {
        glLineWidth(4.0f * pixel_scale);
        line_.set("use_override", view.color == ColorMode::Checker ? 0 : 1);
        seams_->draw(GL_LINES);
        line_.set("use_override", 0);
        preview_->draw(GL_LINES);
        line_.set("round_points", 1);
        line_.set("point_size", 11.0f * pixel_scale);
        picks_->draw(GL_POINTS);
    }
    if (ready && view.mark_faults) draw_fault_dots(pane, pixel_scale);
    glLineWidth(1.0f);
    glDisable(GL_DEPTH_TEST);
}

// Over the layout in UV, so that a face folded under others shows.
void Scene::draw_fault_outlines(const PaneState& pane, float pixel_scale) const {
    line_.set("round_points", 0);
    glLineWidth(std::max(1.0f * pixel_scale, 1.0f));
    faults_[int(pane.stage)].uv_outlines->draw(GL_LINES);
}

// On top in UV; in 3D the depth test keeps the far side's dots hidden.
void Scene::draw_fault_dots(const PaneState& pane, float pixel_scale) const {
    const FaultMarks& m = faults_[int(pane.stage)];
    line_.set("round_points", 1);
    line_.set("point_size", 6.0f * pixel_scale);
    (pane.view == PaneView::UV ? m.uv_dots : m.dots_3d)->draw(GL_POINTS);
}

}  // namespace bfree::viewer
