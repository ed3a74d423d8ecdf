#pragma once
#include <vector>
// Cameras for the panes: an arcball orbit camera for the 3D surface, an orthographic pan/zoom
// camera for the UV layout. Mouse input arrives in normalized pane coordinates ([-1,1], y up).
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace bfree::render {

struct Ray {
    glm::vec3 origin;
    glm::vec3 direction;  // unit
};

class Camera3D {
  public:
    // Shows the box (center, extent) whole, as the camera faces it now, in a pane of the given
    // aspect (width / height), filling at most `fill` of its height and `fill_width` of its
    // width (the rest is left to overlays, as Camera2D::fit), its centre at height `shift` (NDC):
    // a lens shift, so the camera still orbits the box's centre.
    // `points` (a sample of the shape, optional): measured instead of the box's corners, which
    // after an orbit stick out beyond the shape (the hand, turned a little, had shrunk to 2/3).
    void fit(const glm::vec3& center, const glm::vec3& extent, float aspect, float fill = 0.92f, float fill_width = -1.0f,
             float shift = 0.0f, const std::vector<glm::vec3>& points = {});
    // Arcball (Shoemake): rotates as if dragging a sphere from `from` to `to`.
    void orbit(const glm::vec2& from, const glm::vec2& to);
    void pan(const glm::vec2& from, const glm::vec2& to);
    void zoom(float factor);  // > 1 moves closer
    // Turns to look at a box of this extent from the front (along z), or from the side (along
    // x, y still up) where z is over 1.5 times its other sizes, so that a long shape is not
    // seen end-on.
    void face_broad_side(const glm::vec3& extent);
    // Turntable step, for scripts: yaw and pitch in degrees.
    void rotate(float yaw_deg, float pitch_deg);

    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
    Ray ray(const glm::vec2& ndc, float aspect) const;

  private:
    glm::quat rotation_ = glm::quat(1, 0, 0, 0);
    glm::vec3 target_ = glm::vec3(0);
    float distance_ = 3.0f, radius_ = 1.0f;
    float shift_ = 0.0f;  // NDC height of the view's centre (fit)
    static constexpr float kFovY = 0.6f;  // radians
};

class Camera2D {
  public:
    // Shows the box [lo, hi] in a pane of the given aspect (width / height), filling at most
    // `fill` of its height and `fill_width` of its width (the rest is left to overlays), its
    // centre at height `shift` (NDC, -1 bottom to 1 top).
    void fit(const glm::vec2& lo, const glm::vec2& hi, float aspect, float fill = 0.92f, float fill_width = -1.0f,
             float shift = 0.0f);
    void pan(const glm::vec2& from, const glm::vec2& to, float aspect);
    // Zooms about the point under `at` (ndc) so it stays under the mouse.
    void zoom(float factor, const glm::vec2& at, float aspect);
    glm::mat4 matrix(float aspect) const;
    // The UV point under `ndc`.
    glm::vec2 to_world(const glm::vec2& ndc, float aspect) const;

  private:
    glm::vec2 center_ = glm::vec2(0);
    float half_height_ = 1.0f;
};

}  // namespace bfree::render
