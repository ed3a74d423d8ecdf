#pragma once
// The GPU side of the viewer: one mesh per stage (3D positions and that stage's UVs), seam,
// boundary, pick and path overlays, and drawing one pane into its rectangle.
#include <array>
#include <memory>

#include "app/render/gpu_mesh.h"
#include "app/render/line_batch.h"
#include "app/render/shader.h"
#include "app/viewer/document.h"
#include "app/viewer/heatmap.h"
#include "app/viewer/view_state.h"

namespace bfree::viewer {

class Scene {
  public:
    // Compiles the shaders; throws std::runtime_error.
    void init();
    // Re-uploads whatever the document or the colour settings changed since the last call.
    void sync(const Document& doc, const ViewState& view, const HeatmapRanges& ranges);
    void set_preview(const Document& doc, const std::vector<int>& path);
    // Draws pane.rect (window pixels) with `pixel_scale` framebuffer pixels per window pixel.
    void draw_pane(const ViewState& view, const PaneState& pane, int framebuffer_height, float pixel_scale) const;
    // Fits the pane's pending cameras to the mesh and the stage's UV layout, clear of the pane's
    // header and, when `colorbar`, of its colorbar.
    void fit(PaneState& pane, bool colorbar) const;
    bool has_stage(Stage s) const { return stage_ready_[int(s)]; }
    // How stage k's UV map is drawn (display_frame.h): UV pane coordinates are in it.
    const DisplayFrame& uv_frame(int k) const { return uv_frame_[k]; }
    bool has_mesh() const { return original_generation_ >= 0; }  // drawn in 3D, stages or not

  private:
    void upload_stages(const Document& doc);
    void upload_cut_overlay(const Document& doc);
    void upload_uv_lines(const Document& doc);
    void upload_fault_marks(const Document& doc);
    void draw_fault_outlines(const PaneState& pane, float pixel_scale) const;
    void draw_fault_dots(const PaneState& pane, float pixel_scale) const;
    void upload_original(const Document& doc);
    void draw_surface(const PaneState& pane, const ViewState& view, const glm::mat4& mvp, const glm::mat4& mv,
                      int width) const;
    void draw_original(const ViewState& view, const glm::mat4& mvp, const glm::mat4& mv) const;
    float wire_alpha(const PaneState& pane, const glm::mat4& mvp, const glm::mat4& mv, int width) const;
    void render_pane(const ViewState& view, const PaneState& pane, int w, int h, float pixel_scale) const;

    render::ShaderProgram surface_, line_;
    std::array<std::unique_ptr<render::GpuMesh>, kNumStages> stage_mesh_;
    std::array<bool, kNumStages> stage_ready_{};
    std::array<glm::vec2, kNumStages> uv_lo_{}, uv_hi_{};
    std::array<DisplayFrame, kNumStages> uv_frame_{};
    std::array<float, kNumStages> uv_edge_{};  // mean UV edge length per stage (the wireframe's fade)
    float edge_3d_ = 0;                        // mean 3D edge length of the loaded mesh
    std::array<std::unique_ptr<render::LineBatch>, kNumStages> uv_lines_;     // seams, in their chains' colours
    std::array<std::unique_ptr<render::LineBatch>, kNumStages> uv_boundary_;  // the mesh's own boundary loops
    // Per stage, its faults (flipped, degenerate and boundary-crossing faces): outlines in UV and
    // a dot at each one's centre in UV and in 3D, so that a sliver or a face folded under others
    // still shows where the fill alone would not.
    struct FaultMarks {
        std::unique_ptr<render::LineBatch> uv_outlines, uv_dots, dots_3d;
    };
    std::array<FaultMarks, kNumStages> faults_;
    std::unique_ptr<render::LineBatch> seams_, boundary_, picks_, preview_;
    // The mesh as loaded, drawn in 3D where a pane's stage has no result yet: a closed mesh has
    // none until it is cut, and the cut is drawn on it.
    std::unique_ptr<render::GpuMesh> original_;
    int original_generation_ = -1;
    glm::vec3 center_ = glm::vec3(0), extent_ = glm::vec3(1);
    std::vector<glm::vec3> fit_points_;  // up to 4096 of the mesh's vertices, for the 3D fit
    std::vector<glm::vec3> normals_;  // of the loaded mesh, per vertex: smooth across seams
    float radius_ = 1;
    int result_revision_ = -1, cut_revision_ = -1;

    // What the colours were made from, per stage.
    struct ColorKey {
        int revision = -1;
        ColorMode mode = ColorMode::Checker;
        float lo = 0, hi = 0;
        bool operator==(const ColorKey& o) const {
            return revision == o.revision && mode == o.mode && lo == o.lo && hi == o.hi;
        }
    };
    std::array<ColorKey, kNumStages> color_key_{};
};

}  // namespace bfree::viewer
