/**
 * The ribbon's fourth frame option, loaded when it is first chosen (an embed's JavaScript has a budget):
 * three.js's computeFrenetFrames on our curve and the caption's sentence on what it really is.
 */
export { threeFrenetNormalsInto } from '../../render/three-frames';
export { THREE_STRINGS } from './lazy-strings';
