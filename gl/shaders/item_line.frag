#version 450 core
flat in uint vId;
layout(location = 0) out uint oId;
void main() { oId = vId; }
