#include "app/render/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace bfree::render {
namespace {

glm::vec3 on_sphere(const glm::vec2& p) {
    const float d = glm::dot(p, p);
    if (d <= 1.0f) return glm::vec3(p, std::sqrt(1.0f - d));
    return glm::vec3(p / std::sqrt(d), 0.0f);
}

}  // namespace

void Camera3D::fit(const glm::vec3& center, const glm::vec3& extent, float aspect, float fill, float fill_width,
                   float shift, const std::vector<glm::vec3>& points) {
    if (fill_width <= 0.0f) fill_width = fill;
    target_ = center;
    shift_ = shift;
    radius_ = std::max(glm::length(extent) * 0.5f, 1e-6f);
    // The box's half sizes along the screen's axes and its depth, as the camera now faces it:
    // a long shape seen from the side fills the pane (a sphere around the box left the femur
    // at a third of it, and a tighter sphere cut a long shape off).
    glm::vec3 half(0);
    for (const glm::vec3& p : points) half = glm::max(half, glm::abs(rotation_ * (p - center)));
    for (int corner = 0; corner < 8 && points.empty(); ++corner) {
        const glm::vec3 p((corner & 1 ? 0.5f : -0.5f) * extent.x, (corner & 2 ? 0.5f : -0.5f) * extent.y,
                          (corner & 4 ? 0.5f : -0.5f) * extent.z);
        half = glm::max(half, glm::abs(rotation_ * p));
    }
    const float tan_y = std::tan(kFovY * 0.5f), tan_x = tan_y * std::max(aspect, 0.1f);
    distance_ = std::max({half.x / tan_x / std::clamp(fill_width, 0.1f, 1.0f), half.y / tan_y / std::clamp(fill, 0.1f, 1.0f),
                          1e-6f}) + half.z;
}

void Camera3D::face_broad_side(const glm::vec3& extent) {
    // The default front view unless it looks along an axis clearly the longest (end-on: femur
    // 2.5 times its width, pig 1.8); then from the side, along x, keeping y up (view(): z is
    // depth). lion's mask (z 1.05 times its height) keeps its front view.
    const bool end_on = extent.z > 1.5f * std::max(extent.x, extent.y);
    rotation_ = end_on ? glm::angleAxis(-0.5f * float(M_PI), glm::vec3(0, 1, 0)) : glm::quat(1, 0, 0, 0);
}

void Camera3D::orbit(const glm::vec2& from, const glm::vec2& to) {
    const glm::vec3 a = on_sphere(from), b = on_sphere(to);
    const glm::vec3 axis = glm::cross(a, b);
    const float len = glm::length(axis);
    if (len < 1e-7f) return;
    const float angle = std::atan2(len, glm::dot(a, b)) * 2.0f;
    // The drag happens in view space; rotate the world the opposite way around the view axis.
    const glm::vec3 world_axis = glm::inverse(rotation_) * (axis / len);
    rotation_ = glm::normalize(rotation_ * glm::angleAxis(angle, world_axis));
}

void Camera3D::rotate(float yaw_deg, float pitch_deg) {
    const glm::quat yaw = glm::angleAxis(glm::radians(yaw_deg), glm::vec3(0, 1, 0));
    const glm::quat pitch = glm::angleAxis(glm::radians(pitch_deg), glm::vec3(1, 0, 0));
    rotation_ = glm::normalize(pitch * rotation_ * yaw);
}

void Camera3D::pan(const glm::vec2& from, const glm::vec2& to) {
    const float scale = distance_ * std::tan(kFovY * 0.5f);
    const glm::vec3 d_view(-(to - from) * scale, 0.0f);
    target_ += glm::inverse(rotation_) * d_view;
}

void Camera3D::zoom(float factor) {
    distance_ = std::clamp(distance_ / factor, radius_ * 0.05f, radius_ * 50.0f);
}

glm::mat4 Camera3D::view() const {
    return glm::translate(glm::mat4(1), glm::vec3(0, 0, -distance_)) * glm::mat4_cast(rotation_) *
           glm::translate(glm::mat4(1), -target_);
}

glm::mat4 Camera3D::projection(float aspect) const {
    const float near_plane = std::max(distance_ - radius_ * 2.0f, distance_ * 0.01f);
    const glm::mat4 lens = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, shift_, 0.0f));
    return lens * glm::perspective(kFovY, aspect, near_plane, distance_ + radius_ * 2.0f);
}

Ray Camera3D::ray(const glm::vec2& ndc, float aspect) const {
    const glm::mat4 inv = glm::inverse(projection(aspect) * view());
    glm::vec4 a = inv * glm::vec4(ndc, -1.0f, 1.0f);
    glm::vec4 b = inv * glm::vec4(ndc, 1.0f, 1.0f);
    a /= a.w;
    b /= b.w;
    return {glm::vec3(a), glm::normalize(glm::vec3(b - a))};
}

void Camera2D::fit(const glm::vec2& lo, const glm::vec2& hi, float aspect, float fill, float fill_width, float shift) {
    if (fill_width <= 0.0f) fill_width = fill;
    const float half = std::max((hi.y - lo.y) * 0.5f / std::clamp(fill, 0.1f, 1.0f),
                                (hi.x - lo.x) * 0.5f / std::max(aspect, 1e-3f) / std::clamp(fill_width, 0.1f, 1.0f));
    half_height_ = std::max(half, 1e-6f);
    center_ = (lo + hi) * 0.5f - glm::vec2(0.0f, shift * half_height_);
}

glm::vec2 Camera2D::to_world(const glm::vec2& ndc, float aspect) const {
    return center_ + glm::vec2(ndc.x * half_height_ * aspect, ndc.y * half_height_);
}

void Camera2D::pan(const glm::vec2& from, const glm::vec2& to, float aspect) {
    center_ -= to_world(to, aspect) - to_world(from, aspect);
}

void Camera2D::zoom(float factor, const glm::vec2& at, float aspect) {
    const glm::vec2 before = to_world(at, aspect);
    half_height_ = std::max(half_height_ / factor, 1e-7f);
    center_ += before - to_world(at, aspect);
}

glm::mat4 Camera2D::matrix(float aspect) const {
    const float w = half_height_ * std::max(aspect, 1e-3f);
    return glm::ortho(center_.x - w, center_.x + w, center_.y - half_height_, center_.y + half_height_, -1.0f, 1.0f);
}

}  // namespace bfree::render
