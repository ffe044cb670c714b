/**
 * The one tolerance for "is this zero?" decisions in the core (degenerate tangents, coincident points)
 * and the default for float comparisons in tests (`toBeVec`). Values are in lecture units (the views
 * span roughly −10…10), so 1e-9 is far below anything a student can see or type.
 */
export const EPSILON = 1e-9;
