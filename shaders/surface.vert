#version 330 core
// Indexed cut-mesh vertices; per-face colours come from a buffer texture in the fragment shader.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;

uniform mat4 mvp;
uniform mat4 model_view;
uniform int uv_mode;  // 1: lay the mesh out at its UVs (2D view)

out vec3 v_view_pos;
out vec3 v_normal;
out vec2 v_uv;

void main() {
    vec3 p = uv_mode == 1 ? vec3(uv, 0.0) : position;
    gl_Position = mvp * vec4(p, 1.0);
    v_view_pos = (model_view * vec4(p, 1.0)).xyz;
    v_normal = mat3(model_view) * normal;
    v_uv = uv;
}
