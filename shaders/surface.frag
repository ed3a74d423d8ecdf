#version 330 core
in vec3 v_view_pos;
in vec3 v_normal;
in vec2 v_uv;

uniform samplerBuffer face_colors;  // RGBA per face; alpha 1: forced (flipped, degenerate)
uniform int solid;                  // 1: wireframe pass, every fragment `solid_color`; 2: every face `solid_color`, lit
uniform vec3 solid_color;
uniform float solid_alpha;          // the wireframe's: faded where its edges crowd (scene.cpp)

uniform int uv_mode;
uniform int use_checker;     // 1: checkerboard through the UVs, 0: per-face heatmap colour
uniform int checker_style;   // 0: checker, 1: grid lines
uniform float checker_freq;  // cells per UV unit
uniform vec2 checker_origin;
uniform int flat_shading;
uniform vec3 checker_light;
uniform vec3 checker_dark;

out vec4 frag_color;

// Box-filtered checkerboard: the filter width follows the pixel footprint, so far-away or
// strongly shrunk cells fade to grey instead of aliasing into moire.
float checker(vec2 p) {
    vec2 w = max(fwidth(p), vec2(1e-6));
    vec2 i = 2.0 * (abs(fract((p - 0.5 * w) * 0.5) - 0.5) - abs(fract((p + 0.5 * w) * 0.5) - 0.5)) / w;
    return 0.5 - 0.5 * i.x * i.y;
}

float grid(vec2 p) {
    vec2 w = max(fwidth(p), vec2(1e-6));
    vec2 d = abs(fract(p - 0.5) - 0.5) / w;
    return 1.0 - clamp(min(d.x, d.y) - 0.5, 0.0, 1.0);
}

void main() {
    if (solid == 1) {
        frag_color = vec4(solid_color, solid_alpha);
        return;
    }
    vec4 face = solid == 2 ? vec4(solid_color, 0.0) : texelFetch(face_colors, gl_PrimitiveID);
    vec3 base;
    if (solid == 2) {
        base = face.rgb;
    } else if (use_checker == 1 && face.a < 0.5) {
        vec2 p = (v_uv - checker_origin) * checker_freq;
        if (checker_style == 0) {
            base = mix(checker_dark, checker_light, checker(p));
        } else {
            base = mix(checker_light, checker_dark * 0.6, grid(p));
        }
    } else {
        base = face.rgb;
    }
    vec3 c = base;
    if (uv_mode == 0) {
        vec3 n = flat_shading == 1 ? cross(dFdx(v_view_pos), dFdy(v_view_pos)) : v_normal;
        n = normalize(n);
        vec3 l = normalize(vec3(0.3, 0.5, 1.0));
        float diffuse = abs(dot(n, l));  // two-sided: cut surfaces show their inside
        // Forced colours (faults) keep most of their brightness: lit like the rest, a flip
        // facing away read as viridis's dark end.
        c = base * (face.a > 0.5 ? 0.7 + 0.3 * diffuse : 0.35 + 0.65 * diffuse);
    }
    frag_color = vec4(c, 1.0);
}
