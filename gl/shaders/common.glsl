// Shared helpers.
float luminance(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }

// Cole et al. 2006, §3.2: a four-parameter transfer function of emphasis E.
// t = (lo, hi, atLo, atHi): atLo for E <= lo, atHi for E >= hi, linear between.
float transferFn(vec4 t, float E) {
  if (t.y <= t.x) return E >= t.y ? t.w : t.z;
  return mix(t.z, t.w, clamp((E - t.x) / (t.y - t.x), 0.0, 1.0));
}
