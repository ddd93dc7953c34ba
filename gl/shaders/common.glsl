// Shared helpers: luminance, transferFn and the rest of the composite maths, the very text the
// CPU composites compile (core/include/sf/colour/composite_math.h, embedded with the shaders).
#include "composite_math.h"
