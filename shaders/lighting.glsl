// The OpenGL 2.1 lighting equation (GL 2.1 §2.14.1), shared by per_vertex and per_fragment.
// Twin of app/core/lighting.py: the same functions with the same names. All vectors are in eye space.
// Where GL leaves a result undefined, both give it one meaning (no NaN, no inf): the unit vector of a zero
// vector is 0, and att_i's denominator is at least ATTENUATION_DENOMINATOR_MIN.
//
//   c = e_cm + a_cm*a_cs + Σ_i att_i·spot_i·[ a_cm*a_cli + (n⊙VP_pli) d_cm*d_cli + f_i (n⊙ĥ_i)^s_rm s_cm*s_cli ]
//
// The state is GL's (GL 2.1 Table 2.10), each member named after its GL name (GL_SPOT_EXPONENT: spot_exponent)
// or GLSL 1.20's built-in (gl_LightSource[i].spotCosCutoff: spot_cos_cutoff); app/gpu/uniforms.py packs it
// by these names.
// tests/test_twins.py checks that each function here has its numpy twin and the names match the scene's.

const int MAX_LIGHTS = 8;

struct MaterialState {
    vec4 emission;    // e_cm, GL_EMISSION
    vec4 ambient;     // a_cm, GL_AMBIENT
    vec4 diffuse;     // d_cm, GL_DIFFUSE; its alpha is the lit alpha
    vec4 specular;    // s_cm, GL_SPECULAR
    float shininess;  // s_rm, GL_SHININESS, the specular exponent in [0, 128]
};

struct LightState {
    vec4 ambient;                 // a_cli, GL_AMBIENT
    vec4 diffuse;                 // d_cli, GL_DIFFUSE
    vec4 specular;                // s_cli, GL_SPECULAR
    vec4 position;                // P_pli, eye space: (x/w, y/w, z/w, 1) for a point, (unit xyz, 0) for a direction
    vec3 spot_direction;          // ŝ_dli, GL_SPOT_DIRECTION, unit, eye space
    float spot_exponent;          // s_rli, GL_SPOT_EXPONENT, in [0, 128]
    float constant_attenuation;   // k_0i, GL_CONSTANT_ATTENUATION
    float linear_attenuation;     // k_1i, GL_LINEAR_ATTENUATION
    float quadratic_attenuation;  // k_2i, GL_QUADRATIC_ATTENUATION
    float spot_cos_cutoff;        // cos(c_rli), GL_SPOT_CUTOFF's cosine; NO_SPOT when c_rli = 180
};

struct LightModelState {
    vec4 ambient;                  // a_cs, GL_LIGHT_MODEL_AMBIENT
    bool local_viewer;             // v_bs, GL_LIGHT_MODEL_LOCAL_VIEWER
    bool two_side;                 // t_bs, GL_LIGHT_MODEL_TWO_SIDE
    bool separate_specular_color;  // c_es = SEPARATE_SPECULAR_COLOR, GL_LIGHT_MODEL_COLOR_CONTROL
};

// Uploaded once per change of the scene (std140).
layout(std140) uniform LightingState {
    MaterialState front_material;
    MaterialState back_material;
    LightModelState light_model;
    int light_count;                // how many lights are enabled: lights[0 .. light_count-1]
    LightState lights[MAX_LIGHTS];  // the enabled lights only, packed in index order
};

const float NO_SPOT = -1.0;  // cos(c_rli) sentinel for c_rli = 180, as gl_LightSource[i].spotCosCutoff

// ---- what a program variant fixes ----
// One source, two kinds of program. A specialised variant (app/gpu/programs.py) is compiled with #defines
// for what a lesson toggles: the number of enabled lights, each light's kind, the term switches, the factor
// view and the light-model flags. They are constants there, so the compiler unrolls the loop over the lights
// and removes every branch and term that cannot apply (as three.js's program cache and Mesa's own
// fixed-function programs do). Without SPECIALISED the same names read the uniforms: the uniform-driven
// fallback (LIGHTING_LAB_UNIFORM_SHADERS=1), which tests/test_specialised.py compares with the variants.
//
// Term switches: false removes a term; attenuation/spot false set att_i = 1 / spot_i = 1.
// The factor view (the "Show" of a factor): 0 = the lit colour; 1 = Σ_i att_i·d_cli; 2 = Σ_i spot_i·d_cli.
#ifdef SPECIALISED
const bool term_emission = TERM_EMISSION;
const bool term_global_ambient = TERM_GLOBAL_AMBIENT;
const bool term_ambient = TERM_AMBIENT;
const bool term_diffuse = TERM_DIFFUSE;
const bool term_specular = TERM_SPECULAR;
const bool term_attenuation = TERM_ATTENUATION;
const bool term_spot = TERM_SPOT;
const int factor_view = FACTOR_VIEW;
const int f_key = F_KEY;
const int specular_vector = SPECULAR_VECTOR;
const bool clamp_attenuation = CLAMP_ATTENUATION;
const bool unclamped = UNCLAMPED;
// Each enabled light's kind: lights[i] is at a point (P_pli's w ≠ 0), lights[i] has a cone (c_rli ≠ 180).
// A loop that indexes an array of its own trip count is unrolled by Mesa whatever its size, and then each
// light's kind is a constant.
const bool positional_light[] = bool[](POSITIONAL_LIGHTS);
const bool spot_light[] = bool[](SPOT_LIGHTS);
#define IS_POSITIONAL(i) positional_light[i]
#define IS_SPOT(i) spot_light[i]
#else
uniform bool term_emission;
uniform bool term_global_ambient;
uniform bool term_ambient;
uniform bool term_diffuse;
uniform bool term_specular;
uniform bool term_attenuation;
uniform bool term_spot;
uniform int factor_view;
uniform int f_key;
uniform int specular_vector;
uniform bool clamp_attenuation;
uniform bool unclamped;
#define LIGHT_COUNT light_count
#define LOCAL_VIEWER light_model.local_viewer
#define TWO_SIDE light_model.two_side
#define SEPARATE_SPECULAR_COLOR light_model.separate_specular_color
#define IS_POSITIONAL(i) (lights[i].position.w != 0.0)
#define IS_SPOT(i) (lights[i].spot_cos_cutoff != NO_SPOT)
#endif
const int FACTOR_VIEW_ATTENUATION = 1;
const int FACTOR_VIEW_SPOT = 2;

// What GL does to the transformed normal (M⁻¹)ᵀn (GL 2.1 §2.11.3), and ColorMaterial (§2.14.3): which face's
// material tracks the vertex colour (the front material lights back faces too unless two-sided), and which
// colour(s). A variant fixes them; the fallback reads uniforms. GL_RESCALE_NORMAL's factor f changes with the
// object transform, so it is a uniform in both.
#ifdef SPECIALISED
const int normal_rule = NORMAL_RULE;
const bool color_material_front = COLOR_MATERIAL_FRONT;
const bool color_material_back = COLOR_MATERIAL_BACK;
const int color_material_mode = COLOR_MATERIAL_MODE;
#else
uniform int normal_rule;
uniform bool color_material_front;
uniform bool color_material_back;
uniform int color_material_mode;
#endif
uniform float normal_scale;  // f = 1/√(m31² + m32² + m33²) of M⁻¹ (camera.rescale_factor)
const int NORMAL_RULE_NONE = 0;
const int NORMAL_RULE_RESCALE_NORMAL = 1;
const int NORMAL_RULE_NORMALIZE = 2;
const int COLOR_MATERIAL_EMISSION = 0;
const int COLOR_MATERIAL_AMBIENT = 1;
const int COLOR_MATERIAL_DIFFUSE = 2;
const int COLOR_MATERIAL_SPECULAR = 3;
const int COLOR_MATERIAL_AMBIENT_AND_DIFFUSE = 4;

// The figures' equations (app/core/lighting.py, Equation), fixed by a variant as the rest is; GL's equation is
// F_KEY_N_DOT_VP, SPECULAR_VECTOR_HALF, no attenuation clamp, and every figure but the decomposition clamps.
//   f_key: what f_i is keyed on: n·VP_pli (GL 2.1 eq. 2.2), n·ĥ_i (the student's rule, wrong), or nothing
//          (f_i = 1, the textbook formula has no f_i).
//   specular_vector: the highlight's cosine: n·ĥ_i (eq. 2.3's half vector) or R·VP_e (the reflection vector).
//   clamp_attenuation: the textbook's f_att = min(att_i, 1) scales the three terms instead of att_i.
//   unclamped: c_pri = the whole sum before any clamp (§2.14.6 not applied), alpha 1, c_sec = 0, and the colour
//              sum adds without clamping: the decomposition and the clamp overlay read it from float targets.
const int F_KEY_N_DOT_VP = 0;
const int F_KEY_N_DOT_H = 1;
const int F_KEY_NONE = 2;
const int SPECULAR_VECTOR_HALF = 0;
const int SPECULAR_VECTOR_REFLECTION = 1;

// Flat shading (glShadeModel(GL_FLAT), GL 2.1 §2.14.7) is the per-vertex pair compiled with FLAT_SHADING, as a
// variant and as the uniform-driven fallback: the vertex colours are `flat`, so every fragment of a triangle
// gets the lit colours of its provoking vertex, the last of its three (GL_LAST_VERTEX_CONVENTION: GL 2.1's
// rule, which the renderer sets at every pass). Otherwise they are interpolated (GL_SMOOTH, Gouraud).
#ifdef FLAT_SHADING
#define VERTEX_COLOR_INTERPOLATION flat
#else
#define VERTEX_COLOR_INTERPOLATION smooth
#endif

const float ATTENUATION_DENOMINATOR_MIN = 1e-6;  // app.model: att_i ≤ 10⁶, never 1/0
const float SPECULAR_FACTOR_MAX = 1e38;  // app.model: f_i·(n⊙ĥ_i)^s_rm of a long normal (§2.11.3) stays finite

// v / |v|, or 0 where v = 0 (GLSL's normalize is undefined there). A multiplication by the inverse square
// root, as Mesa's fixed-function programs normalise: no division and no square root, the slow ones on a CPU.
vec3 safe_normalize(vec3 v) {
    float squared = dot(v, v);
    return squared > 0.0 ? v * inversesqrt(squared) : vec3(0.0);
}

// The eye normal the equation uses, from (M⁻¹)ᵀn: GL_NORMALIZE makes it unit, GL_RESCALE_NORMAL multiplies it
// by f, neither leaves it as transformed (every dot product with it then scales by its length).
vec3 scaled_normal(vec3 n, int rule, float rescale) {
    if (rule == NORMAL_RULE_NORMALIZE) return safe_normalize(n);
    if (rule == NORMAL_RULE_RESCALE_NORMAL) return n * rescale;
    return n;
}

// The material with glColorMaterial's colour(s) replaced by the vertex's current colour (GL 2.1 §2.14.3).
MaterialState tracked_material(MaterialState material, vec4 color, int mode) {
    MaterialState tracked = material;
    if (mode == COLOR_MATERIAL_EMISSION) tracked.emission = color;
    if (mode == COLOR_MATERIAL_AMBIENT || mode == COLOR_MATERIAL_AMBIENT_AND_DIFFUSE) tracked.ambient = color;
    if (mode == COLOR_MATERIAL_DIFFUSE || mode == COLOR_MATERIAL_AMBIENT_AND_DIFFUSE) tracked.diffuse = color;
    if (mode == COLOR_MATERIAL_SPECULAR) tracked.specular = color;
    return tracked;
}

// VP_pli, the unit vector from V to the light (0 at the light itself); `distance` gets ‖VP_pli‖,
// 0 for a directional light, whose position is already a unit direction. positional: P_pli's w ≠ 0.
vec3 light_vector(LightState light, bool positional, vec3 V, out float distance) {
    if (!positional) {
        distance = 0.0;
        return light.position.xyz;
    }
    vec3 to_light = light.position.xyz - V;
    float squared = dot(to_light, to_light);
    float inverse = squared > 0.0 ? inversesqrt(squared) : 0.0;  // 1/‖VP_pli‖, as safe_normalize has it
    distance = squared * inverse;
    return to_light * inverse;
}

// att_i: GL 2.1 spec eq. 2.4. Exactly 1 for a directional light.
float attenuation(LightState light, bool positional, float distance) {
    if (!positional) return 1.0;
    float k0 = light.constant_attenuation, k1 = light.linear_attenuation, k2 = light.quadratic_attenuation;
    return 1.0 / max(k0 + k1 * distance + k2 * distance * distance, ATTENUATION_DENOMINATOR_MIN);
}

// spot_i: GL 2.1 spec eq. 2.5. Applies to directional lights too; 1 only when c_rli = 180 (is_spot false).
float spot_factor(LightState light, bool is_spot, vec3 VP) {
    if (!is_spot) return 1.0;
    float cos_angle = dot(-VP, light.spot_direction);  // P_pliV·ŝ_dli
    if (cos_angle < light.spot_cos_cutoff) return 0.0;  // unclamped, unlike eq. 2.5's ⊙: a deviation shared with Mesa
    float exponent = light.spot_exponent;
    return exponent == 0.0 ? 1.0 : pow(max(cos_angle, 0.0), exponent);  // GLSL pow(0, 0) is undefined
}

// VP_e: toward the viewer. Local viewer: normalize(−V); else the viewer at (0, 0, ∞).
vec3 eye_vector(vec3 V, bool local_viewer) {
    return local_viewer ? safe_normalize(-V) : vec3(0.0, 0.0, 1.0);
}

// ĥ_i: GL 2.1 spec eq. 2.3, normalised; 0 where the light shines straight at the viewer (h_i = 0).
vec3 half_vector(vec3 VP, vec3 toward_eye) {
    return safe_normalize(VP + toward_eye);
}

// n⊙VP_pli = max(n·VP_pli, 0), from the unclamped n·VP_pli.
float diffuse_factor(float n_dot_vp) {
    return max(n_dot_vp, 0.0);
}

// f_i: GL 2.1 spec eq. 2.2. Keyed on n·VP_pli (the light in front of the surface), not on n·ĥ_i.
float specular_switch(float n_dot_vp) {
    return n_dot_vp > 0.0 ? 1.0 : 0.0;
}

// What f_i is keyed on (f_key): GL's n·VP_pli, the student's n·ĥ_i, or 1 (no f_i: specular_switch gives 1).
float specular_key(float n_dot_vp, float n_dot_h) {
    if (f_key == F_KEY_N_DOT_H) return n_dot_h;
    if (f_key == F_KEY_NONE) return 1.0;
    return n_dot_vp;
}

// R, the reflection of VP_pli about n: 2(n·VP_pli)n − VP_pli (unit when n and VP_pli are), eye space.
vec3 reflection_vector(vec3 VP, vec3 n) {
    return 2.0 * dot(n, VP) * n - VP;
}

// f_i·(n⊙ĥ_i)^s_rm from the unclamped n·VP_pli and n·ĥ_i. With s_rm = 0 the factor is f_i (0⁰ = 1).
float specular_factor(float n_dot_vp, float n_dot_h, float shininess) {
    float f = specular_switch(n_dot_vp);
    if (shininess == 0.0) return f;
    float n_odot_h = max(n_dot_h, 0.0);  // n⊙ĥ_i
    return min(f * pow(n_odot_h, shininess), SPECULAR_FACTOR_MAX);  // a long normal's power stays finite
}

// c_pri and c_sec, each clamped to [0, 1] (GL 2.1 §2.14.6), for vertex V with normal n (scaled_normal's).
// The factor view is a branch of it: c_pri = Σ_i att_i·d_cli or Σ_i spot_i·d_cli, c_sec = 0.
void lit_colors(vec3 V, vec3 n, MaterialState material, out vec4 primary, out vec4 secondary) {
    vec3 unlit = vec3(0.0);  // the scene colour, never attenuated
    if (term_emission) unlit += material.emission.rgb;  // e_cm
    if (term_global_ambient) unlit += material.ambient.rgb * light_model.ambient.rgb;  // a_cm*a_cs
    vec3 ambient_and_diffuse = vec3(0.0);
    vec3 specular = vec3(0.0);
    vec3 factor_shown = vec3(0.0);  // the factor view: each light's att_i or spot_i in its colour d_cli
    vec3 toward_eye = eye_vector(V, LOCAL_VIEWER);  // VP_e, eye space
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        LightState light = lights[i];
        float distance;
        vec3 VP = light_vector(light, IS_POSITIONAL(i), V, distance);  // VP_pli, unit, eye space
        float att = term_attenuation ? attenuation(light, IS_POSITIONAL(i), distance) : 1.0;
        float spot = term_spot ? spot_factor(light, IS_SPOT(i), VP) : 1.0;
        // att_i·spot_i scales all three terms, the per-light ambient included (the textbook's f_att: min(att_i, 1))
        float scale = (clamp_attenuation ? min(att, 1.0) : att) * spot;
        factor_shown += (factor_view == FACTOR_VIEW_SPOT ? spot : att) * light.diffuse.rgb;
        float n_dot_vp = dot(n, VP);  // n·VP_pli, unclamped: f_i needs its sign
        float n_dot_h = dot(n, half_vector(VP, toward_eye));  // n·ĥ_i, unclamped
        float specular_cosine = specular_vector == SPECULAR_VECTOR_REFLECTION
            ? dot(reflection_vector(VP, n), toward_eye) : n_dot_h;  // n·ĥ_i, or R·VP_e; unclamped
        // Each term is a per-vertex scale times a product of two uniform colours (as app/core/lighting.py has
        // it): the product is computed once for all the vertices a SIMD lane group shades.
        if (term_ambient) ambient_and_diffuse += scale * (material.ambient.rgb * light.ambient.rgb);
        if (term_diffuse) ambient_and_diffuse += scale * diffuse_factor(n_dot_vp)
                                                 * (material.diffuse.rgb * light.diffuse.rgb);
        if (term_specular) specular += scale * specular_factor(specular_key(n_dot_vp, n_dot_h), specular_cosine,
                                                               material.shininess)
                                       * (material.specular.rgb * light.specular.rgb);
    }
    float alpha = clamp(material.diffuse.a, 0.0, 1.0);  // A is d_cm's alpha
    if (factor_view != 0) {
        primary = vec4(clamp(factor_shown, 0.0, 1.0), 1.0);
        secondary = vec4(0.0, 0.0, 0.0, 1.0);
    } else if (unclamped) {  // the sum before the clamp; alpha 1 marks the pixels the object covers
        primary = vec4(unlit + ambient_and_diffuse + specular, 1.0);
        secondary = vec4(0.0, 0.0, 0.0, 1.0);
    } else if (SEPARATE_SPECULAR_COLOR) {
        primary = vec4(clamp(unlit + ambient_and_diffuse, 0.0, 1.0), alpha);
        secondary = vec4(clamp(specular, 0.0, 1.0), 1.0);
    } else {
        primary = vec4(clamp(unlit + ambient_and_diffuse + specular, 0.0, 1.0), alpha);
        secondary = vec4(0.0, 0.0, 0.0, 1.0);
    }
}

// Colour sum (GL 2.1 §3.9): clamp(c_pri + c_sec), alpha from c_pri; not clamped in the `unclamped` figures.
vec4 color_sum(vec4 primary, vec4 secondary) {
    vec3 sum = primary.rgb + secondary.rgb;
    return vec4(unclamped ? sum : clamp(sum, 0.0, 1.0), primary.a);
}
