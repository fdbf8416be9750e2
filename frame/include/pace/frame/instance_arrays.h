/* The per-instance arrays of an instance set: the one place an array is listed, read by C++
 * (instance_set.hpp) and by the GPU culling's GLSL (shaders/gpu_cull.comp, into which the build
 * splices this file). Plain macros, so both languages read them.
 *
 * X(name, plural, bytes): the array of instance_state's field `name` (whose type it holds), read
 * and written through instance_set::plural() and rewrite_plural(), `bytes` per element (1, or a
 * multiple of 4). Generated from it: the set's arrays and their place in a region (each array
 * after the one before, padded to whole words), their accessors, the copies GPU culling keeps of
 * them and the word (name_at) where its shader finds each. What a new array costs beyond its line:
 * its field in instance_state, and whatever reads it (the CPU queue, gpu_cull.comp's gather).
 */
#ifndef PACE_INSTANCE_ARRAYS_H
#define PACE_INSTANCE_ARRAYS_H

#define PACE_INSTANCE_ARRAYS(X) \
    X(position, positions, 12)  \
    X(rotation, rotations, 16)  \
    X(scale, scales, 4)         \
    X(tint, tints, 4)           \
    X(variant, variants, 1)     \
    X(animation, animations, 16)

#endif
