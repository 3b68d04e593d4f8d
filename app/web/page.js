// Lighting Lab's web page: the lesson's scene drawn with WebGL2 by the app's own shaders (GLSL ES 3.00 made
// from shaders/lighting.glsl by app/core/web_page.py), driven as the app's renderer drives its uniform-driven
// programs; the panel is lil-gui. The scene is the preset itself (DATA.preset, as presets.dumps writes it):
// every slider writes into it, and Download preset saves it as it is.
"use strict";

const DATA = JSON.parse(document.getElementById("lab-data").textContent);
const T = DATA.text;
const TERMS = ["emission", "global_ambient", "ambient", "diffuse", "specular", "attenuation", "spot"];
const ADDITIVE = TERMS.slice(0, 5);  // what Shift+1–5 solos (term_switches.ADDITIVE_TERMS)
const FACTORS = ["attenuation", "spot"];  // what Shift+6, Shift+7 show alone (FACTOR_VIEWS 1, 2)
const SHADINGS = ["per_vertex", "flat", "per_fragment"];
const ORBIT_DEG_PER_EM = 6.0, EM_PX = 16, ZOOM_PER_WHEEL_STEP = 0.9;  // as the app's 3D view
const NO_SPOT = -1.0;  // lighting.glsl's cos(c_rli) for c_rli = 180
const format = (text, values) => text.replace(/\{(\w+)\}/g, (all, key) => (key in values ? values[key] : all));
const clone = (value) => JSON.parse(JSON.stringify(value));

// ---- matrices: column-major Float64Array(16), GL's storage order; the math of app/core/camera.py ----
const Mat = {
  identity() { const m = new Float64Array(16); m[0] = m[5] = m[10] = m[15] = 1; return m; },
  mul(a, b) {  // a · b
    const r = new Float64Array(16);
    for (let c = 0; c < 4; c++) for (let row = 0; row < 4; row++) {
      let sum = 0;
      for (let k = 0; k < 4; k++) sum += a[k * 4 + row] * b[c * 4 + k];
      r[c * 4 + row] = sum;
    }
    return r;
  },
  apply(m, v) {  // m · v for a 4-vector
    const r = [0, 0, 0, 0];
    for (let row = 0; row < 4; row++) r[row] = m[row] * v[0] + m[4 + row] * v[1] + m[8 + row] * v[2] + m[12 + row] * v[3];
    return r;
  },
  apply3(m, v) {  // the upper 3×3 of m · v
    const r = [0, 0, 0];
    for (let row = 0; row < 3; row++) r[row] = m[row] * v[0] + m[4 + row] * v[1] + m[8 + row] * v[2];
    return r;
  },
  fromRows(rows) { const m = new Float64Array(16); rows.forEach((row, r) => row.forEach((v, c) => { m[c * 4 + r] = v; })); return m; },
};
const dot3 = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const sub3 = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add3 = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const scale3 = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
const norm3 = (a) => Math.sqrt(dot3(a, a));
function unit(v) {  // camera.unit: scaled first, so tiny or huge components stay exact
  const big = Math.max(Math.abs(v[0]), Math.abs(v[1]), Math.abs(v[2]));
  const s = [v[0] / big, v[1] / big, v[2] / big];
  const length = Math.sqrt(dot3(s, s));
  return [s[0] / length, s[1] / length, s[2] / length];
}
function lookAt(eye, target, up) {  // gluLookAt
  const forward = unit(sub3(target, eye));
  const side = unit(cross(forward, unit(up)));
  const trueUp = cross(side, forward);
  const back = [-forward[0], -forward[1], -forward[2]];
  const rows = [side, trueUp, back];
  const t = rows.map((row) => -(row[0] * eye[0] + row[1] * eye[1] + row[2] * eye[2]));
  return Mat.fromRows([[...side, t[0]], [...trueUp, t[1]], [...back, t[2]], [0, 0, 0, 1]]);
}
function perspective(fovY, aspect, near, far) {  // gluPerspective
  const f = 1 / Math.tan((fovY * Math.PI / 180) / 2);
  return Mat.fromRows([[f / aspect, 0, 0, 0], [0, f, 0, 0],
    [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)], [0, 0, -1, 0]]);
}
function frustum(l, r, b, t, n, f) {  // glFrustum
  return Mat.fromRows([[2 * n / (r - l), 0, (r + l) / (r - l), 0], [0, 2 * n / (t - b), (t + b) / (t - b), 0],
    [0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)], [0, 0, -1, 0]]);
}
function ortho(l, r, b, t, n, f) {  // glOrtho
  return Mat.fromRows([[2 / (r - l), 0, 0, -(r + l) / (r - l)], [0, 2 / (t - b), 0, -(t + b) / (t - b)],
    [0, 0, -2 / (f - n), -(f + n) / (f - n)], [0, 0, 0, 1]]);
}
function inverse3(m) {  // the inverse of m's upper 3×3, as rows
  const a = [[m[0], m[4], m[8]], [m[1], m[5], m[9]], [m[2], m[6], m[10]]];
  const det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
    + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  const c = (r0, c0, r1, c1) => a[r0][c0] * a[r1][c1] - a[r0][c1] * a[r1][c0];
  return [[c(1, 1, 2, 2) / det, -c(0, 1, 2, 2) / det, c(0, 1, 1, 2) / det],
    [-c(1, 0, 2, 2) / det, c(0, 0, 2, 2) / det, -c(0, 0, 1, 2) / det],
    [c(1, 0, 2, 1) / det, -c(0, 0, 2, 1) / det, c(0, 0, 1, 1) / det]];
}
function normalMatrix(mv) {  // (M⁻¹)ᵀ of the modelview's 3×3, column-major for uniformMatrix3fv
  const inv = inverse3(mv);  // rows of M⁻¹: column j of (M⁻¹)ᵀ is row j of M⁻¹
  return new Float32Array([...inv[0], ...inv[1], ...inv[2]]);
}
function rescaleFactor(mv) {  // GL_RESCALE_NORMAL's f = 1/√(m31² + m32² + m33²) of M⁻¹ (camera.rescale_factor)
  const third = inverse3(mv)[2];
  return 1 / Math.sqrt(dot3(third, third));
}

// ---- the camera, from the preset's camera section (versions 1–3: a look-at and gluPerspective; 4: any) ----
function projectionOf(camera) {
  if (camera.projection) return camera.projection;
  return { kind: "perspective", fov_y_deg: camera.fov_y_deg, near: camera.near, far: camera.far };
}
function viewMatrix(camera) {
  return camera.view_matrix ? Float64Array.from(camera.view_matrix) : lookAt(camera.eye, camera.target, camera.up);
}
function projectionMatrix(camera, aspect) {  // camera.projection_matrix
  const p = projectionOf(camera);
  if (p.kind === "matrix") return Float64Array.from(p.matrix);
  if (p.kind === "frustum") return frustum(p.left, p.right, p.bottom, p.top, p.near, p.far);
  if (p.kind === "ortho") return ortho(p.left, p.right, p.bottom, p.top, p.near, p.far);
  return perspective(p.fov_y_deg, aspect, p.near, p.far);
}
function asLookAt(camera) {  // camera.as_look_at: a view matrix becomes the look-at that makes the same view
  if (!camera.view_matrix) return;
  const v = camera.view_matrix;  // column-major
  const rot = [[v[0], v[4], v[8]], [v[1], v[5], v[9]], [v[2], v[6], v[10]]], t = [v[12], v[13], v[14]];
  const eye = [0, 1, 2].map((j) => -(rot[0][j] * t[0] + rot[1][j] * t[1] + rot[2][j] * t[2]));
  const forward = rot[2].map((x) => -x);
  const distance = Math.max(norm3(eye), 1);
  camera.eye = eye;
  camera.target = add3(eye, scale3(forward, distance));
  camera.up = rot[1].slice();
  delete camera.view_matrix;
}
function rotate(v, axis, angle) {  // Rodrigues, as camera._rotate
  const c = Math.cos(angle), s = Math.sin(angle);
  return add3(add3(scale3(v, c), scale3(cross(axis, v), s)), scale3(axis, dot3(axis, v) * (1 - c)));
}
function orbit(camera, yawDeg, pitchDeg) {  // camera.orbit
  asLookAt(camera);
  const target = camera.target, up = unitLength(camera.up);
  let offset = sub3(camera.eye, target);
  const radius = norm3(offset);
  const direction = scale3(offset, 1 / radius);
  const elevation = Math.asin(Math.min(1, Math.max(-1, dot3(direction, up)))) * 180 / Math.PI;
  pitchDeg = Math.min(89, Math.max(-89, elevation + pitchDeg)) - elevation;
  offset = rotate(offset, up, yawDeg * Math.PI / 180);
  const side = cross(up, offset);
  if (norm3(side) > 1e-12) offset = rotate(offset, scale3(side, 1 / norm3(side)), -pitchDeg * Math.PI / 180);
  camera.eye = add3(target, offset);
}
function unitLength(v) { return scale3(v, 1 / norm3(v)); }
function dolly(camera, factor) {  // camera.dolly
  asLookAt(camera);
  const offset = sub3(camera.eye, camera.target);
  const distance = norm3(offset);
  const wanted = Math.min(50, Math.max(0.2, distance * factor));
  camera.eye = add3(camera.target, scale3(offset, wanted / distance));
}
function fittedSize(width, height, viewport) {  // camera.fitted_size
  if (!viewport || width <= 0 || height <= 0) return [width, height];
  const s = Math.min(width / viewport[0], height / viewport[1]);
  return [Math.max(1, Math.min(width, Math.round(viewport[0] * s))), Math.max(1, Math.min(height, Math.round(viewport[1] * s)))];
}

// ---- the scene: the preset, read where its version keeps each thing ----
const lab = {
  preset: clone(DATA.preset),
  factorView: null,  // null, "attenuation" or "spot": a factor shown alone (Shift+6, Shift+7)
  solo: null,  // {term, saved}: the soloed term and the switches from before (term_switches.solo)
  selected: 0,  // the object the Material section edits
  probe: null,  // the last clicked point: {x, y} in canvas pixels, and its readout
};
const objectMaterials = (preset, index) => (preset.version >= 4 ? preset.objects[index].material : preset.material);
const shadingOf = (preset) => preset.view.shading;

function eyeLights(preset, view) {  // lighting.eye_space_lights
  const lights = [];
  preset.lights.forEach((light, index) => {
    if (!light.enabled) return;
    let position = light.position.slice(), direction = light.spot_direction.slice();
    if (light.space === "world") { position = Mat.apply(view, position); direction = Mat.apply3(view, direction); }
    position = position[3] === 0 ? [...unit(position.slice(0, 3)), 0]
      : [position[0] / position[3], position[1] / position[3], position[2] / position[3], 1];
    const isSpot = light.spot_cutoff !== DATA.ranges.no_cone;
    const cosCutoff = light.spot_cutoff === 90 ? 0 : Math.max(Math.cos(light.spot_cutoff * Math.PI / 180), 0);
    lights.push({ index, light, position, spot_direction: unit(direction), spot_cos_cutoff: isSpot ? cosCutoff : NO_SPOT });
  });
  return lights;
}
function tracked(object, preset, face) {  // lighting.tracked_face
  const side = face === "back" && preset.light_model.two_side ? "back" : "front";
  return object.color_material.enabled && (object.color_material.face === side || object.color_material.face === "front_and_back");
}

// ---- WebGL2 ----
const canvas = document.getElementById("view");
const gl = canvas.getContext("webgl2", { antialias: false, preserveDrawingBuffer: true, premultipliedAlpha: false, alpha: false });
const ATTRIBUTES = { in_position: 0, in_normal: 1, in_color: 2 };
const programs = {};
// A program of DATA.programs, or (`defines` given) a variant of it: the same source with #defines after its
// precisions, as app/gpu/programs.py specialises it (Variant.defines), compiled once and kept (the least recently
// used dropped beyond MAX_VARIANTS).
const MAX_VARIANTS = 24;
function withDefines(text, defines) {
  const lines = Object.entries(defines).map(([name, value]) => `#define ${name} ${value}`.trimEnd());
  return text.replace("precision highp int;\n", `precision highp int;\n${lines.join("\n")}\n`);
}
function program(name, defines = null) {
  const key = defines ? `${name} ${JSON.stringify(defines)}` : name;
  if (programs[key]) {
    const found = programs[key];
    delete programs[key];
    programs[key] = found;  // the most recently used last
    return found;
  }
  const plain = DATA.programs[name];
  const source = defines ? { vertex: withDefines(plain.vertex, defines), fragment: withDefines(plain.fragment, defines) }
    : plain;
  const shader = (type, text) => {
    const s = gl.createShader(type);
    gl.shaderSource(s, text); gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(`${name}: ${gl.getShaderInfoLog(s)}`);
    return s;
  };
  const p = gl.createProgram();
  gl.attachShader(p, shader(gl.VERTEX_SHADER, source.vertex));
  gl.attachShader(p, shader(gl.FRAGMENT_SHADER, source.fragment));
  for (const [attribute, location] of Object.entries(ATTRIBUTES)) gl.bindAttribLocation(p, location, attribute);
  gl.linkProgram(p);
  if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error(`${name}: ${gl.getProgramInfoLog(p)}`);
  const uniforms = {};
  for (let i = 0; i < gl.getProgramParameter(p, gl.ACTIVE_UNIFORMS); i++) {
    const info = gl.getActiveUniform(p, i);
    const location = gl.getUniformLocation(p, info.name);
    if (location) uniforms[info.name] = location;
  }
  const block = gl.getUniformBlockIndex(p, "LightingState");
  let members = null, blockSize = 0;
  if (block !== gl.INVALID_INDEX) {
    gl.uniformBlockBinding(p, block, 0);
    blockSize = gl.getActiveUniformBlockParameter(p, block, gl.UNIFORM_BLOCK_DATA_SIZE);
    const indices = gl.getActiveUniformBlockParameter(p, block, gl.UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES);
    const offsets = gl.getActiveUniforms(p, indices, gl.UNIFORM_OFFSET);
    members = {};  // "lights[2].spot_exponent" → byte offset, as the driver lays the block out (std140)
    Array.from(indices).forEach((index, k) => {
      members[gl.getActiveUniform(p, index).name.replace(/^LightingState\./, "")] = offsets[k];
    });
  }
  programs[key] = { p, uniforms, members, blockSize };
  const variants = Object.keys(programs).filter((k) => k.includes(" "));
  if (variants.length > MAX_VARIANTS) {
    gl.deleteProgram(programs[variants[0]].p);
    delete programs[variants[0]];
  }
  return programs[key];
}

// The #defines of the variant that draws `object` as the fallback would with these switches (programs.Variant
// .defines): every switch a constant, so the compiler drops what cannot apply. Unlike variant_for it does not
// normalise what cannot change the colour (fewer variants there); the picture is the same.
let specialised = true;
function variantDefines(preset, object, terms, factorView, lights) {
  const glsl = (on) => (on ? "true" : "false");
  const slots = lights.length ? lights : [null];  // GLSL has no empty arrays: one unread entry for no light
  const model = preset.light_model;
  const colorMaterial = object.color_material;
  return {
    SPECIALISED: "", LIGHT_COUNT: String(lights.length),  // flat's FLAT_SHADING is in its program's source
    POSITIONAL_LIGHTS: slots.map((eye) => glsl(eye && eye.position[3] !== 0)).join(", "),
    SPOT_LIGHTS: slots.map((eye) => glsl(eye && eye.spot_cos_cutoff !== NO_SPOT)).join(", "),
    ...Object.fromEntries(TERMS.map((term) => [`TERM_${term.toUpperCase()}`, glsl(terms[term])])),
    FACTOR_VIEW: String({ attenuation: 1, spot: 2 }[factorView] || 0), LOCAL_VIEWER: glsl(model.local_viewer),
    TWO_SIDE: glsl(model.two_side), SEPARATE_SPECULAR_COLOR: glsl(model.color_control === "separate_specular_color"),
    F_KEY: "0", SPECULAR_VECTOR: "0", CLAMP_ATTENUATION: "false", UNCLAMPED: "false",
    NORMAL_RULE: String(object.normal_rule), COLOR_MATERIAL_FRONT: glsl(tracked(object, preset, "front")),
    COLOR_MATERIAL_BACK: glsl(model.two_side && tracked(object, preset, "back")),
    COLOR_MATERIAL_MODE: String(colorMaterial.mode),
  };
}

const bytes = (b64) => { const s = atob(b64); const a = new Uint8Array(s.length); for (let i = 0; i < s.length; i++) a[i] = s.charCodeAt(i); return a.buffer; };
let objects = [];  // DATA.objects with their GPU buffers
function uploadObjects() {
  const meshes = DATA.meshes.map((mesh) => ({
    positions: new Float32Array(bytes(mesh.positions)), normals: new Float32Array(bytes(mesh.normals)),
    indices: new Uint32Array(bytes(mesh.indices)), lines: mesh.lines,
  }));
  objects = DATA.objects.map((object) => {
    const mesh = meshes[object.mesh];
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    const attribute = (location, data, size) => {
      const buffer = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
      gl.enableVertexAttribArray(location);
      gl.vertexAttribPointer(location, size, gl.FLOAT, false, 0, 0);
    };
    attribute(ATTRIBUTES.in_position, mesh.positions, 3);
    attribute(ATTRIBUTES.in_normal, mesh.normals, 3);
    attribute(ATTRIBUTES.in_color, new Float32Array(bytes(object.colors)), 4);
    const indexBuffer = gl.createBuffer();
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, indexBuffer);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, mesh.indices, gl.STATIC_DRAW);
    gl.bindVertexArray(null);
    return { ...object, vao, count: mesh.indices.length, lines: mesh.lines, model: Float64Array.from(object.model),
      ubo: gl.createBuffer() };
  });
}

// The LightingState block (uniforms.lighting_block), written member by member at the driver's offsets.
function lightingBlock(prog, preset, materials, lights) {
  const data = new DataView(new ArrayBuffer(prog.blockSize));
  const m = prog.members;
  const put = (name, value) => {
    const offset = m[name];
    if (offset === undefined) return;  // a member the compiler dropped
    if (Array.isArray(value)) value.forEach((v, k) => data.setFloat32(offset + 4 * k, v, true));
    else if (typeof value === "boolean") data.setUint32(offset, value ? 1 : 0, true);
    else data.setFloat32(offset, value, true);
  };
  for (const face of ["front", "back"]) {
    const material = materials[face];
    for (const key of ["emission", "ambient", "diffuse", "specular", "shininess"]) put(`${face}_material.${key}`, material[key]);
  }
  const model = preset.light_model;
  put("light_model.ambient", model.ambient);
  put("light_model.local_viewer", model.local_viewer);
  put("light_model.two_side", model.two_side);
  put("light_model.separate_specular_color", model.color_control === "separate_specular_color");
  if (m.light_count !== undefined) data.setInt32(m.light_count, lights.length, true);
  lights.forEach((eye, slot) => {
    const light = eye.light;
    for (const key of ["ambient", "diffuse", "specular", "spot_exponent", "constant_attenuation", "linear_attenuation",
      "quadratic_attenuation"]) put(`lights[${slot}].${key}`, light[key]);
    put(`lights[${slot}].position`, eye.position);
    put(`lights[${slot}].spot_direction`, eye.spot_direction);
    put(`lights[${slot}].spot_cos_cutoff`, eye.spot_cos_cutoff);
  });
  return data.buffer;
}

// One pass: the scene's objects (or `only` one) drawn as the renderer's render() draws them.
// options: {shading, terms, factorView, unclamped, lights (replacing the scene's eye lights), materials(index),
//           colorMaterial (false: none tracked), program (a name of DATA.programs, for every lit object)}
function drawScene(preset, width, height, options = {}) {
  const view = viewMatrix(preset.camera);
  const projection = new Float32Array(projectionMatrix(preset.camera, width / Math.max(height, 1)));
  const lights = options.lights || eyeLights(preset, view);
  const shading = options.shading || shadingOf(preset);
  const terms = options.terms || preset.terms;
  gl.enable(gl.DEPTH_TEST);
  gl.depthFunc(gl.LESS);
  gl.disable(gl.BLEND);
  objects.forEach((object, index) => {
    if (options.only !== undefined && options.only !== index) return;
    const modelView = Mat.mul(view, object.model);
    let prog;
    if (object.lighting) {
      prog = options.program || !specialised ? program(options.program || shading)
        : program(shading, variantDefines(preset, object, terms, options.factorView, lights));
      gl.useProgram(prog.p);
      const materials = options.materials ? options.materials(index) : objectMaterials(preset, index);
      if (prog.members) {  // the probe's program has no lighting block
        gl.bindBuffer(gl.UNIFORM_BUFFER, object.ubo);
        gl.bufferData(gl.UNIFORM_BUFFER, lightingBlock(prog, preset, materials, lights), gl.DYNAMIC_DRAW);
        gl.bindBufferBase(gl.UNIFORM_BUFFER, 0, object.ubo);
      }
      const u = prog.uniforms;
      const set = (name, f, value) => { if (u[name]) f(u[name], value); };
      const bool = (location, value) => gl.uniform1i(location, value ? 1 : 0);
      TERMS.forEach((term) => set(`term_${term}`, bool, terms[term]));
      set("factor_view", (l, v) => gl.uniform1i(l, v), { attenuation: 1, spot: 2 }[options.factorView] || 0);
      set("f_key", (l, v) => gl.uniform1i(l, v), 0);  // GL's equation: f_i on n·VP_pli
      set("specular_vector", (l, v) => gl.uniform1i(l, v), 0);  // n·ĥ_i
      set("clamp_attenuation", bool, false);
      set("unclamped", bool, !!options.unclamped);
      const colorMaterial = options.colorMaterial !== false;
      set("normal_rule", (l, v) => gl.uniform1i(l, v), object.normal_rule);
      set("color_material_front", bool, colorMaterial && tracked(object, preset, "front"));
      set("color_material_back", bool, colorMaterial && preset.light_model.two_side && tracked(object, preset, "back"));
      set("color_material_mode", (l, v) => gl.uniform1i(l, v), object.color_material.mode);
      set("normal_scale", (l, v) => gl.uniform1f(l, v), rescaleFactor(modelView));
      set("normal_matrix", (l, v) => gl.uniformMatrix3fv(l, false, v), normalMatrix(modelView));
      set("object_index", (l, v) => gl.uniform1f(l, v), index);
    } else {
      if (options.program) return;  // the probe's passes read lit objects only
      prog = program(shading === "flat" ? "unlit_flat" : "unlit");
      gl.useProgram(prog.p);
    }
    if (prog.uniforms.model_view) gl.uniformMatrix4fv(prog.uniforms.model_view, false, new Float32Array(modelView));
    if (prog.uniforms.projection) gl.uniformMatrix4fv(prog.uniforms.projection, false, projection);
    gl.frontFace(object.faces.front_face === "cw" ? gl.CW : gl.CCW);
    if (object.faces.cull_face === "none") gl.disable(gl.CULL_FACE);
    else {
      gl.enable(gl.CULL_FACE);
      gl.cullFace({ front: gl.FRONT, back: gl.BACK, front_and_back: gl.FRONT_AND_BACK }[object.faces.cull_face]);
    }
    gl.bindVertexArray(object.vao);
    gl.drawElements(object.lines ? gl.LINES : gl.TRIANGLES, object.count, gl.UNSIGNED_INT, 0);
  });
  gl.bindVertexArray(null);
  gl.disable(gl.CULL_FACE);
  gl.frontFace(gl.CCW);
}

// The picture: the background over the whole canvas, the scene in the viewport's shape, centred (offscreen.render_image).
function sceneRect(width, height) {
  const [w, h] = fittedSize(width, height, lab.preset.camera.viewport);
  const left = Math.floor((width - w) / 2), top = Math.floor((height - h) / 2);
  return { x: left, y: height - top - h, w, h, left, top };
}
let frames = 0;
function draw() {
  const width = canvas.width, height = canvas.height;
  const background = lab.preset.view.background;
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.viewport(0, 0, width, height);
  gl.disable(gl.SCISSOR_TEST);
  gl.clearColor(background[0], background[1], background[2], 1);
  gl.clearDepth(1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  const rect = sceneRect(width, height);
  gl.viewport(rect.x, rect.y, rect.w, rect.h);
  drawScene(lab.preset, rect.w, rect.h, { factorView: lab.factorView });
  frames++;
}
let pending = false;
function redraw() {  // one draw at the next frame, only when something changed
  if (pending) return;
  pending = true;
  requestAnimationFrame(() => { pending = false; resize(); draw(); updateCaption(); });
}
function resize() {
  if (document.body.classList.contains("figure")) {
    const [w, h] = DATA.size;
    if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
    canvas.style.width = `${w / devicePixelRatio}px`;
    canvas.style.height = `${h / devicePixelRatio}px`;
    return;
  }
  canvas.style.width = canvas.style.height = "";
  const box = canvas.getBoundingClientRect();
  const w = Math.max(1, Math.round(box.width * devicePixelRatio)), h = Math.max(1, Math.round(box.height * devicePixelRatio));
  if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
}

// ---- the probe: the equation at a pixel, each term drawn alone by the per-fragment shader into a float target ----
let probeTarget = null, floatTargets = false;
function floatTarget(width, height) {
  if (probeTarget && probeTarget.width === width && probeTarget.height === height) return probeTarget;
  const textures = [0, 1, 2].map(() => {
    const t = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, width, height);
    return t;
  });
  const depth = gl.createRenderbuffer();
  gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, width, height);
  const framebuffer = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
  textures.forEach((t, k) => gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + k, gl.TEXTURE_2D, t, 0));
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
  probeTarget = { framebuffer, width, height };
  return probeTarget;
}
// One pass into the float target at pixel (x, y) of the scene's rect (y down), read back: the RGBA of attachment k.
function readPass(x, y, rect, options, attachments = 1, pass = null) {
  const target = floatTarget(rect.w, rect.h);
  gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
  gl.drawBuffers([gl.COLOR_ATTACHMENT0, gl.COLOR_ATTACHMENT1, gl.COLOR_ATTACHMENT2].slice(0, attachments));
  gl.viewport(0, 0, rect.w, rect.h);
  gl.enable(gl.SCISSOR_TEST);
  gl.scissor(x, rect.h - 1 - y, 1, 1);
  for (let k = 0; k < attachments; k++) gl.clearBufferfv(gl.COLOR, k, [0, 0, 0, 0]);
  gl.clearBufferfi(gl.DEPTH_STENCIL, 0, 1, 0);
  (pass || drawScene)(lab.preset, rect.w, rect.h, options);
  const results = [];
  for (let k = 0; k < attachments; k++) {
    gl.readBuffer(gl.COLOR_ATTACHMENT0 + k);
    const pixel = new Float32Array(4);
    gl.readPixels(x, rect.h - 1 - y, 1, 1, gl.RGBA, gl.FLOAT, pixel);
    results.push(Array.from(pixel));
  }
  gl.disable(gl.SCISSOR_TEST);
  gl.readBuffer(gl.COLOR_ATTACHMENT0);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  return results;
}
const ONES = [1, 1, 1, 1];
function probeAt(canvasX, canvasY) {
  if (!floatTargets) return { x: canvasX, y: canvasY, noFloat: true };
  const rect = sceneRect(canvas.width, canvas.height);
  const x = canvasX - rect.left, y = canvasY - rect.top;
  if (x < 0 || y < 0 || x >= rect.w || y >= rect.h) return null;
  const [position, normal, which] = readPass(x, y, rect, { program: "probe" }, 3);
  if (position[3] === 0) return { x: canvasX, y: canvasY, background: true };
  const index = Math.round(which[1]);
  const preset = lab.preset;
  const view = viewMatrix(preset.camera);
  const all = eyeLights(preset, view);
  const only = (solo, extra = {}) => ({ program: "per_fragment", only: index, unclamped: true,
    terms: { ...Object.fromEntries(TERMS.map((t) => [t, preset.terms[t]])), ...Object.fromEntries(ADDITIVE.map((t) => [t, t === solo])), ...extra.terms },
    ...extra.options });
  const value = (options) => readPass(x, y, rect, options)[0].slice(0, 3);
  const read = {
    V: position.slice(0, 3), n: normal.slice(0, 3), face: normal[3] > 0.5 ? "front" : "back", object: index,
    emission: value(only("emission")), global_ambient: value(only("global_ambient")), lights: [],
  };
  const unitMaterial = () => ({ front: { emission: ONES, ambient: ONES, diffuse: ONES, specular: ONES,
    shininess: objectMaterials(preset, index).front.shininess }, back: { emission: ONES, ambient: ONES, diffuse: ONES,
    specular: ONES, shininess: objectMaterials(preset, index).back.shininess } });
  for (const eye of all) {
    const alone = [eye];
    const white = [{ ...eye, light: { ...eye.light, ambient: ONES, diffuse: ONES, specular: ONES } }];
    const factor = (solo, att, spot) => value({ ...only(solo, { terms: { attenuation: att, spot } }), lights: white,
      materials: unitMaterial, colorMaterial: false })[0];
    read.lights.push({
      i: eye.index,
      ambient: value({ ...only("ambient"), lights: alone }),
      diffuse: value({ ...only("diffuse"), lights: alone }),
      specular: value({ ...only("specular"), lights: alone }),
      att: factor("ambient", true, false),  // att_i·1·1
      spot: factor("ambient", false, true),  // spot_i·1·1
      n_dot_vp: factor("diffuse", false, false),  // n⊙VP_pli
      specular_factor: factor("specular", false, false),  // f_i·(n⊙ĥ_i)^s_rm
    });
  }
  read.sum = value({ program: "per_fragment", only: index, unclamped: true });  // c_pri + c_sec before the clamps
  read.c = value({ program: "per_fragment", only: index });  // c, clamped (GL 2.1 §2.14.6)
  const shown = new Uint8Array(4);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.readPixels(canvasX, canvas.height - 1 - canvasY, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, shown);
  read.shown = Array.from(shown.slice(0, 3), (v) => v / 255);
  return { x: canvasX, y: canvasY, read };
}

const number = (v) => (Math.abs(v) < 5e-7 ? "0" : v.toFixed(4).replace(/\.?0+$/, ""));
const vector = (v) => `(${v.map(number).join(", ")})`;
const swatch = (c) => `<span class="swatch" style="background:rgb(${c.map((v) => Math.round(Math.min(1, Math.max(0, v)) * 255)).join(",")})"></span>`;
function showProbe() {
  const body = document.getElementById("probe-body");
  const probe = lab.probe;
  if (!probe) { body.textContent = T.probe_hint; return; }
  if (probe.background) { body.textContent = T.probe_background; return; }
  if (probe.noFloat) { body.textContent = T.probe_no_float; return; }
  const r = probe.read;
  const rows = [["V", vector(r.V)], ["n", vector(r.n)], ["e_cm", swatch(r.emission) + vector(r.emission)],
    ["a_cm*a_cs", swatch(r.global_ambient) + vector(r.global_ambient)]];
  if (DATA.objects.length > 1) rows.unshift([T.object, String(r.object + 1) + (DATA.objects[r.object].name ? ` · ${DATA.objects[r.object].name}` : "")]);
  for (const l of r.lights) {
    const i = l.i;
    rows.push([`att_${i}`, number(l.att)], [`spot_${i}`, number(l.spot)], [`n⊙VP_pl${i}`, number(l.n_dot_vp)],
      [`f_${i}·(n⊙ĥ_${i})^s_rm`, number(l.specular_factor)],
      [`att_${i}·spot_${i}·a_cm*a_cl${i}`, swatch(l.ambient) + vector(l.ambient)],
      [`att_${i}·spot_${i}·(n⊙VP_pl${i}) d_cm*d_cl${i}`, swatch(l.diffuse) + vector(l.diffuse)],
      [`att_${i}·spot_${i}·f_${i}·(n⊙ĥ_${i})^s_rm s_cm*s_cl${i}`, swatch(l.specular) + vector(l.specular)]);
  }
  rows.push(["Σ", swatch(r.sum) + vector(r.sum)], ["c", swatch(r.c) + vector(r.c)],
    [T.shown, swatch(r.shown) + vector(r.shown)]);
  const escape = (s) => s.replace(/&/g, "&amp;").replace(/</g, "&lt;");
  body.innerHTML = `<p>${escape(T.probe_per_fragment)}</p><table>${rows.map(([k, v]) => `<tr><td>${escape(k)}</td><td class="value">${v}</td></tr>`).join("")}</table>`
    + (shadingOf(lab.preset) !== "per_fragment" ? `<p>${escape(format(T.probe_blended, { shading: T[shadingOf(lab.preset)] }))}</p>` : "");
}
function probeAgain() {  // the pinned point's numbers after an edit
  if (!lab.probe) return;
  draw();
  lab.probe = probeAt(lab.probe.x, lab.probe.y) || lab.probe;
  showProbe();
}

// ---- the term switches and keys (app/core/term_switches.py) ----
function activeSolo() {
  if (!lab.solo) return null;
  return ADDITIVE.every((t) => lab.preset.terms[t] === (t === lab.solo.term)) ? lab.solo.term : null;
}
function toggleTerm(term) { lab.preset.terms[term] = !lab.preset.terms[term]; }
function soloTerm(term) {
  const current = activeSolo();
  if (current === term) { Object.assign(lab.preset.terms, lab.solo.saved); lab.solo = null; return; }
  lab.factorView = null;
  const saved = current === null ? Object.fromEntries(ADDITIVE.map((t) => [t, lab.preset.terms[t]])) : lab.solo.saved;
  ADDITIVE.forEach((t) => { lab.preset.terms[t] = t === term; });
  lab.solo = { term, saved };
}
function allOn() { TERMS.forEach((t) => { lab.preset.terms[t] = true; }); lab.solo = null; lab.factorView = null; }
function showFactor(factor) { lab.factorView = lab.factorView === factor ? null : factor; }
function updateCaption() {
  let text = "";
  if (lab.factorView) text = format(T.showing, { factor: lab.factorView === "attenuation" ? "att_i" : "spot_i" });
  else {
    const solo = activeSolo();
    const parts = solo ? [format(T.solo, { term: DATA.terms[solo] })] : [];
    const off = TERMS.filter((t) => !lab.preset.terms[t] && (!solo || FACTORS.includes(t))).map((t) => DATA.terms[t]);
    if (off.length) parts.push(format(T.off, { terms: off.join(", ") }));
    text = parts.join("; ");
  }
  document.getElementById("caption").textContent = text;
}
function changed() { gui.controllersRecursive().forEach((c) => c.updateDisplay()); redraw(); requestAnimationFrame(probeAgain); }
document.addEventListener("keydown", (event) => {
  if (event.target instanceof HTMLInputElement || event.target instanceof HTMLSelectElement || event.ctrlKey || event.metaKey || event.altKey) return;
  const digit = /^Digit([0-9])$/.exec(event.code);
  if (!digit) return;
  const n = Number(digit[1]);
  if (n === 0) allOn();
  else if (event.shiftKey && n <= 5) soloTerm(ADDITIVE[n - 1]);
  else if (event.shiftKey && n <= 7) showFactor(FACTORS[n - 6]);
  else if (!event.shiftKey && n <= 7) toggleTerm(TERMS[n - 1]);
  else return;
  event.preventDefault();
  changed();
});

// ---- the 3D view: drag to orbit, wheel to zoom, click to probe ----
let press = null;
canvas.addEventListener("pointerdown", (event) => {
  press = { x: event.clientX, y: event.clientY, lastX: event.clientX, lastY: event.clientY, moved: false };
  canvas.setPointerCapture(event.pointerId);
});
canvas.addEventListener("pointermove", (event) => {
  if (!press) return;
  if (Math.hypot(event.clientX - press.x, event.clientY - press.y) > 4) press.moved = true;
  if (!press.moved) return;
  const dx = event.clientX - press.lastX, dy = event.clientY - press.lastY;
  press.lastX = event.clientX; press.lastY = event.clientY;
  orbit(lab.preset.camera, -dx / EM_PX * ORBIT_DEG_PER_EM, -dy / EM_PX * ORBIT_DEG_PER_EM);
  redraw();
});
canvas.addEventListener("pointerup", (event) => {
  if (press && !press.moved) {
    const box = canvas.getBoundingClientRect();
    const x = Math.floor((event.clientX - box.left) * canvas.width / box.width);
    const y = Math.floor((event.clientY - box.top) * canvas.height / box.height);
    draw();
    lab.probe = probeAt(x, y);
    showProbe();
    document.getElementById("probe").scrollIntoView({ block: "nearest", behavior: "smooth" });
  } else if (press) requestAnimationFrame(probeAgain);
  press = null;
});
canvas.addEventListener("wheel", (event) => {
  event.preventDefault();
  dolly(lab.preset.camera, ZOOM_PER_WHEEL_STEP ** (-Math.sign(event.deltaY)));
  redraw();
  requestAnimationFrame(probeAgain);
}, { passive: false });

// ---- messages ----
function say(text, problem = false) {
  const status = document.getElementById("status");
  status.textContent = text;
  status.className = problem ? "shown problem" : "shown";
  clearTimeout(say.timer);
  say.timer = setTimeout(() => { status.className = ""; }, problem ? 12000 : 5000);
}

// ---- presets: download the scene as it is, open one dropped on the page or chosen ----
function download() {
  const name = `${DATA.source}-edited.json`;
  const blob = new Blob([JSON.stringify(lab.preset, null, 2) + "\n"], { type: "application/json" });
  const link = document.createElement("a");
  link.href = URL.createObjectURL(blob);
  link.download = name;
  document.body.appendChild(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(link.href), 1000);
  say(format(T.downloaded, { name }));
}
// What a preset holds besides what the page edits: its objects. Two presets with equal objects draw the same meshes.
function objectsPart(preset) {
  const rest = clone(preset);
  for (const key of ["$schema", "name", "notes", "material", "light_model", "lights", "terms", "camera"]) delete rest[key];
  if (rest.view) { delete rest.view.shading; delete rest.view.background; }
  if (Array.isArray(rest.objects)) rest.objects.forEach((o) => delete o.material);
  const sorted = (v) => (Array.isArray(v) ? v.map(sorted) : v && typeof v === "object"
    ? Object.fromEntries(Object.keys(v).sort().map((k) => [k, sorted(v[k])])) : v);
  return JSON.stringify(sorted(rest));
}
const isNumber = (v) => typeof v === "number" && Number.isFinite(v);
const isVector = (v, n) => Array.isArray(v) && v.length === n && v.every(isNumber);
// The first thing the page cannot read in `preset`, or null: every value the page draws from, with GL's ranges.
function problemOf(preset) {
  if (!preset || typeof preset !== "object" || preset.format !== "lighting-lab-preset") return "format";
  if (![1, 2, 3, 4].includes(preset.version)) return "version";
  const materials = preset.version >= 4 ? (preset.objects || []).map((o) => o && o.material) : [preset.material];
  for (const m of materials) for (const face of ["front", "back"]) {
    const f = m && m[face];
    if (!f) return `material.${face}`;
    for (const key of ["emission", "ambient", "diffuse", "specular"]) if (!isVector(f[key], 4)) return `material.${face}.${key}`;
    if (!isNumber(f.shininess) || f.shininess < 0 || f.shininess > 128) return `material.${face}.shininess`;
  }
  const model = preset.light_model;
  if (!model || !isVector(model.ambient, 4) || typeof model.local_viewer !== "boolean" || typeof model.two_side !== "boolean"
    || !["single_color", "separate_specular_color"].includes(model.color_control)) return "light_model";
  if (!Array.isArray(preset.lights) || preset.lights.length !== DATA.ranges.lights) return "lights";
  for (const [i, l] of preset.lights.entries()) {
    const bad = typeof l.enabled !== "boolean" || !["eye", "world"].includes(l.space) || !isVector(l.position, 4)
      || !["ambient", "diffuse", "specular"].every((k) => isVector(l[k], 4)) || !isVector(l.spot_direction, 3)
      || !isNumber(l.spot_exponent) || l.spot_exponent < 0 || l.spot_exponent > 128
      || !isNumber(l.spot_cutoff) || !((l.spot_cutoff >= 0 && l.spot_cutoff <= 90) || l.spot_cutoff === 180)
      || !["constant_attenuation", "linear_attenuation", "quadratic_attenuation"].every((k) => isNumber(l[k]) && l[k] >= 0);
    if (bad) return `lights[${i}]`;
  }
  if (!preset.terms || !TERMS.every((t) => typeof preset.terms[t] === "boolean")) return "terms";
  if (!preset.view || !SHADINGS.includes(preset.view.shading) || !isVector(preset.view.background, 3)) return "view";
  const c = preset.camera;
  if (!c || !isVector(c.eye, 3) || !isVector(c.target, 3) || !isVector(c.up, 3)) return "camera";
  return null;
}
function openText(text, name) {
  let preset;
  try { preset = JSON.parse(text); } catch (error) { say(format(T.not_preset, { name, reason: "JSON" }), true); return false; }
  const problem = problemOf(preset);
  if (problem) { say(format(T.not_preset, { name, reason: problem }), true); return false; }
  if (objectsPart(preset) !== objectsPart(DATA.preset)) { say(format(T.other_objects, { name }), true); return false; }
  lab.preset = preset;
  lab.solo = null; lab.factorView = null; lab.selected = 0; lab.probe = null;
  buildPanel();
  showProbe();
  changed();
  say(format(T.opened, { name }));
  return true;
}
function openFile(file) { file.text().then((text) => openText(text, file.name)); }
document.getElementById("open-file").addEventListener("change", (event) => {
  const file = event.target.files[0];
  if (file) openFile(file);
  event.target.value = "";
});
window.addEventListener("dragover", (event) => { event.preventDefault(); document.body.classList.add("dragging"); });
window.addEventListener("dragleave", () => document.body.classList.remove("dragging"));
window.addEventListener("drop", (event) => {
  event.preventDefault();
  document.body.classList.remove("dragging");
  const file = event.dataTransfer && event.dataTransfer.files[0];
  if (file) openFile(file);
});

// ---- the panel (lil-gui) ----
let gui = null;
function colour(folder, array, label) {  // an RGBA colour of the preset: lil-gui edits its RGB, the alpha stays
  const proxy = { value: array.slice(0, 3).map((v) => Math.min(1, Math.max(0, v))) };
  return folder.addColor(proxy, "value").name(label).onChange((v) => { array[0] = v[0]; array[1] = v[1]; array[2] = v[2]; changed(); })
    .listen(false);
}
function range(value, low, high) { return [Math.min(low, value), Math.max(high, value)]; }
function buildPanel() {
  if (gui) gui.destroy();
  gui = new lil.GUI({ container: document.getElementById("panel"), injectStyles: false, title: "Lighting Lab" });
  const preset = lab.preset;
  const actions = {
    reset: () => { lab.preset = clone(DATA.preset); lab.solo = null; lab.factorView = null; lab.probe = null; buildPanel(); showProbe(); changed(); },
    resetView: () => { lab.preset.camera = clone(DATA.preset.camera); changed(); },
    zoomIn: () => { dolly(lab.preset.camera, ZOOM_PER_WHEEL_STEP ** 2); changed(); },
    zoomOut: () => { dolly(lab.preset.camera, ZOOM_PER_WHEEL_STEP ** -2); changed(); },
    download,
    open: () => document.getElementById("open-file").click(),
  };
  gui.add(actions, "reset").name(T.reset);
  gui.add(actions, "resetView").name(T.reset_view);
  gui.add(actions, "zoomIn").name(T.zoom_in);
  gui.add(actions, "zoomOut").name(T.zoom_out);
  gui.add(actions, "download").name(T.download);
  gui.add(actions, "open").name(T.open);
  gui.add(preset.view, "shading", Object.fromEntries(SHADINGS.map((s) => [T[s], s]))).name(T.shading).onChange(changed);
  const terms = gui.addFolder(T.terms);
  TERMS.forEach((term, k) => terms.add(preset.terms, term).name(`${k + 1} · ${DATA.terms[term]}`).onChange(() => { lab.solo = lab.solo && activeSolo() ? lab.solo : null; changed(); }));

  const material = gui.addFolder(T.material);
  if (DATA.objects.length > 1) {
    const names = Object.fromEntries(DATA.objects.map((o, i) => [`${i + 1} · ${o.name || ""}`, i]));
    material.add(lab, "selected", names).name(T.object).onChange(buildPanel);
  }
  const materials = objectMaterials(preset, lab.selected);
  const faces = preset.light_model.two_side ? ["front", "back"] : ["front"];
  for (const face of faces) {
    const m = materials[face];
    const folder = faces.length > 1 ? material.addFolder(T[face]) : material;
    const suffix = face === "back" ? T.back_suffix : "";
    colour(folder, m.emission, `e_cm${suffix}`);
    colour(folder, m.ambient, `a_cm${suffix}`);
    colour(folder, m.diffuse, `d_cm${suffix}`);
    colour(folder, m.specular, `s_cm${suffix}`);
    folder.add(m, "shininess", ...DATA.ranges.shininess, 0.1).name(`s_rm${suffix}`).onChange(changed);
  }

  const model = gui.addFolder(T.light_model);
  colour(model, preset.light_model.ambient, "a_cs");
  model.add(preset.light_model, "local_viewer").name(T.local_viewer).onChange(changed);
  model.add(preset.light_model, "two_side").name(T.two_side).onChange(() => { buildPanel(); changed(); });
  model.add(preset.light_model, "color_control", ["single_color", "separate_specular_color"]).name("c_es").onChange(changed);

  preset.lights.forEach((light, i) => {
    if (!DATA.preset.lights[i].enabled && !light.enabled) return;  // the lesson's lights
    const folder = gui.addFolder(format(T.light, { i }));
    folder.add(light, "enabled").name(`${T.enabled} (GL_LIGHT${i})`).onChange(changed);
    colour(folder, light.ambient, `a_cl${i}`);
    colour(folder, light.diffuse, `d_cl${i}`);
    colour(folder, light.specular, `s_cl${i}`);
    ["x", "y", "z"].forEach((axis, k) => {
      const proxy = { value: light.position[k] };
      folder.add(proxy, "value", ...range(light.position[k], -10, 10), 0.01).name(`P_pl${i}.${axis}`)
        .onChange((v) => { light.position[k] = v; changed(); });
    });
    const kind = { directional: light.position[3] === 0 };
    folder.add(kind, "directional").name(T.directional).onChange((v) => { light.position[3] = v ? 0 : 1; changed(); });
    ["x", "y", "z"].forEach((axis, k) => {
      const proxy = { value: light.spot_direction[k] };
      folder.add(proxy, "value", ...range(light.spot_direction[k], -1, 1), 0.01).name(`s_dl${i}.${axis}`)
        .onChange((v) => { light.spot_direction[k] = v; changed(); });
    });
    folder.add(light, "spot_exponent", ...DATA.ranges.spot_exponent, 0.1).name(`s_rl${i}`).onChange(changed);
    const cone = { none: light.spot_cutoff === DATA.ranges.no_cone, cutoff: light.spot_cutoff === DATA.ranges.no_cone ? 45 : light.spot_cutoff };
    const cutoff = folder.add(cone, "cutoff", ...DATA.ranges.spot_cutoff, 0.1).name(`c_rl${i}`)
      .onChange((v) => { if (!cone.none) { light.spot_cutoff = v; changed(); } });
    folder.add(cone, "none").name(T.no_cone).onChange((v) => { light.spot_cutoff = v ? DATA.ranges.no_cone : cone.cutoff; cutoff.enable(!v); changed(); });
    cutoff.enable(!cone.none);
    [["constant_attenuation", "k_0"], ["linear_attenuation", "k_1"], ["quadratic_attenuation", "k_2"]].forEach(([key, symbol]) => {
      folder.add(light, key, ...range(light[key], 0, 4), 0.001).name(`${symbol}${i}`).onChange(changed);
    });
  });
}

// ---- start ----
window.lab = {
  get preset() { return lab.preset; },
  get probe() { return lab.probe; },
  get frames() { return frames; },
  ready: false,
  error: null,
  draw() { resize(); draw(); },
  probeAt(x, y) { draw(); lab.probe = probeAt(x, y); showProbe(); return lab.probe; },
  orbit(yaw, pitch) { orbit(lab.preset.camera, yaw, pitch); },
  // Draw with the specialised variants (true, the default) or the uniform-driven programs only, as
  // LIGHTING_LAB_UNIFORM_SHADERS=1 does in the app: the tests compare the two.
  set specialised(on) { specialised = !!on; },
  get specialised() { return specialised; },
  // The median seconds of `count` frames while the camera turns 1° a frame, each drawn and finished (a pixel read
  // back waits for the GPU): what a drag costs, for python -m app.bench.
  timeFrames(count) {
    const times = [], pixel = new Uint8Array(4);
    for (let k = 0; k < count; k++) {
      const start = performance.now();
      orbit(lab.preset.camera, 1, 0);
      draw();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      times.push(performance.now() - start);
    }
    times.sort((a, b) => a - b);
    return times[count >> 1] / 1000;
  },
  openText,
  problemOf,
};
function start() {
  document.body.classList.toggle("figure", location.hash === "#figure");
  document.getElementById("lesson-title").textContent = DATA.title;
  document.getElementById("lesson-notes").textContent = DATA.notes;
  document.getElementById("keys").textContent = T.keys;
  document.getElementById("probe-title").textContent = T.probe_title;
  floatTargets = !!(gl && gl.getExtension("EXT_color_buffer_float"));  // the probe's; the picture needs none
  if (!gl) {
    window.lab.error = T.no_webgl;
    say(T.no_webgl, true);
    document.getElementById("status").classList.add("shown");
    clearTimeout(say.timer);
    return;
  }
  try {
    uploadObjects();
    buildPanel();
    showProbe();
    resize();
    draw();
    updateCaption();
  } catch (error) {
    window.lab.error = String(error.message || error);
    say(window.lab.error, true);
    return;
  }
  window.lab.ready = true;
}
window.addEventListener("hashchange", () => { document.body.classList.toggle("figure", location.hash === "#figure"); redraw(); });
window.addEventListener("resize", redraw);
start();
