// Shared helpers.
float luminance(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }

// Cole et al. 2006, §3.2: a four-parameter transfer function of emphasis E, prepared on the CPU
// (ColourRenderer's tf) as t = (scale, offset, atLo, atHi): atLo for E <= lo, atHi for E >= hi,
// linear between — one multiply-add, no branch or division per pixel.
float transferFn(vec4 t, float E) { return mix(t.z, t.w, clamp(E * t.x + t.y, 0.0, 1.0)); }
