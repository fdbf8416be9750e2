#version 450

// No colour: the depth test and write are all a shadow map needs.
void main() {}
