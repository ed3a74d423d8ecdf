#version 330 core
// One corner per vertex (glDrawArrays on unindexed triangles), so gl_VertexID % 3 is the corner
// and per-face colours need no provoking-vertex tricks.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 color;

uniform mat4 mvp;
uniform mat4 model_view;
uniform int uv_mode;  // 1: lay the mesh out at its UVs (2D view)

out vec3 v_view_pos;
out vec3 v_normal;
out vec2 v_uv;
out vec4 v_color;
out vec3 v_bary;

void main() {
    vec3 p = uv_mode == 1 ? vec3(uv, 0.0) : position;
    gl_Position = mvp * vec4(p, 1.0);
    v_view_pos = (model_view * vec4(p, 1.0)).xyz;
    v_normal = mat3(model_view) * normal;
    v_uv = uv;
    v_color = color;
    int c = gl_VertexID % 3;
    v_bary = vec3(c == 0, c == 1, c == 2);
}
