// The colour pass's readable lighting (Cole et al. 2006, §3.2: the model's colours): a key light
// plus an ambient term softened by a sky factor; two-sided, as CAD exports flip faces freely.
uniform vec3 uEye;
uniform vec3 uLightDir;  // towards the light, world space
uniform float uAmbient;
uniform float uKey;
uniform int uQuantize;

// n: unit normal, p: a point of the surface (world space).
float lightOf(vec3 n, vec3 p) {
  if (dot(n, uEye - p) < 0.0) n = -n;
  float diffuse = max(dot(n, uLightDir), 0.0);
  // A soft sky term keeps faces turned from the key light readable.
  float sky = 0.5 + 0.5 * n.y;
  float light = uAmbient * mix(0.75, 1.0, sky) + uKey * diffuse;
  if (uQuantize > 0) light = (floor(light * float(uQuantize)) + 0.5) / float(uQuantize);
  return light;
}
