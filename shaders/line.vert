#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 color;

uniform mat4 mvp;
uniform float depth_bias;  // pulls seams and points towards the viewer so they sit on the surface
uniform float point_size;
uniform int use_override;        // 1: every vertex `override_color` (boundary lines over viridis)
uniform vec3 override_color;

out vec3 v_color;

void main() {
    gl_Position = mvp * vec4(position, 1.0);
    gl_Position.z -= depth_bias * gl_Position.w;
    gl_PointSize = point_size;
    v_color = use_override == 1 ? override_color : color;
}
