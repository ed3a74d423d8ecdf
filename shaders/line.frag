#version 330 core
in vec3 v_color;
uniform int round_points;
out vec4 frag_color;

void main() {
    if (round_points == 1) {
        vec2 d = gl_PointCoord - vec2(0.5);
        float r = dot(d, d);
        if (r > 0.25) discard;
        // a dark rim keeps the dot visible on light and dark checker cells alike
        frag_color = vec4(r > 0.12 ? vec3(0.05) : v_color, 1.0);
        return;
    }
    frag_color = vec4(v_color, 1.0);
}
