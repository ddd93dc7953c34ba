#version 450 core
// Item buffer (Cole et al. 2006, §3.3): polygons carry ID 0; they only occlude.
layout(location = 0) out uint oId;
void main() { oId = 0u; }
