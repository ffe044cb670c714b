/**
 * Inbetween's curve core: every parametric curve of the lecture, pure TypeScript (no DOM, no three.js).
 *
 * Conventions: points/vectors are plain number arrays (2D or 3D; any dimension works); matrices are
 * row-major number[][] as printed in the lecture, Q(t) = [t³ t² t 1] · M · G, t ∈ [0, 1] (clamped);
 * transformation matrices (matrix.ts) act on column vectors, p′ = M·p, so world = parent · local.
 * Point-returning functions take an optional trailing `out`, write into it and return it (allocating
 * only when it is omitted); out may alias an input. Bad input throws a RangeError naming the argument.
 */
export { EPSILON } from './epsilon';
export type { DerivativeOrder, Matrix, Matrix4, ReadonlyMatrix, ReadonlyVec, SampleBuffer, SampleOrder, Vec } from './types';
export { HERMITE, BEZIER, CATMULL_ROM, B_SPLINE, basisWeights, basisWeightsDerivative } from './basis';
export { lerp, cubicPoint, cubicDerivative, powerCoefficients, hermite, naturalCubic } from './cubic';
export type { NaturalCubic } from './cubic';
export { bernstein, deCasteljau, deCasteljauInto, deCasteljauLevelStart, bezierPoint, bezierDerivative, splitBezier } from './bezier';
export type { Spline } from './spline';
export { hermiteSpline, bezierSpline, bezierSegments, bSpline, catmullRom, catmullRomSequence, catmullRomTangents, naturalSpline } from './splines';
export type { BSplineOptions, CatmullRomEnds, CatmullRomOptions, CatmullRomSequence, NaturalSpline } from './splines';
export { bSplineBasis } from './bspline-basis';
export { continuity, continuityClass, imposeContinuity } from './continuity';
export type { ContinuityClass, ContinuityLevel, ContinuityReport } from './continuity';
export { arcLength } from './arclength';
export type { ArcLength } from './arclength';
export { curvature, curvatureVector, torsion, minimumSpeed } from './differential';
export type { SlowestPoint } from './differential';
export {
  frenetFrame,
  frenetFramesInto,
  parallelTransportFrames,
  parallelTransportFramesInto,
  parallelTransportSteps,
  rotationMinimizingFrames,
  rotationMinimizingFramesInto,
  holonomyAngle,
  distributeTwistInto,
  chordLengthsInto,
  normalAnglesInto,
  cumulativeIntegralInto,
  rotateAboutAxis,
} from './frames';
export type { FrenetFrame, TransportStep } from './frames';
export { ribbonInto, tubeInto, ribbonIndices, tubeIndices, MAX_TUBE_SIDES } from './sweep';
export { curvatureCombInto } from './comb';
export { conditionNumber } from './conditioning';
export type { MatrixNorm } from './conditioning';
export { nearestParameter } from './nearest';
export { seededRandom } from './random';
export { convexHull, insideConvex } from './hull';
export { segmentsMovedBy } from './local-control';
export { pointsOnCurve, selfIntersections } from './shape';
export type { SelfIntersection } from './shape';
export { formatNumber, formatTick, niceRange, niceStep } from './format';
/** Out-parameter vector functions (gl-matrix's shape): `vec.add(out, a, b)`, `vec.scaleAndAdd`, `vec.cross`, … */
export * as vec from './vec';
export { wrapAngle, wrapDegrees, wrapDelta } from './angle';
export { shownStep, stepProgress } from './steps';
export { poseText, translationInto, traversalStep } from './scene-steps';
export type { TraversalStep } from './scene-steps';
export { awayFromZero, centreTranslationInto, consistentObjects, cornerScaleInto, jointTranslationInto, partsPose, partsPoseInto, placeInto, replaced, robotHammerObjects, roundTo } from './placing';
export type { JointMove, PartsPose } from './placing';
export { clampToRectInto } from './rect';
export { boundingSphereInto, fitDistance } from './camera-fit';
export type { Sphere } from './camera-fit';
export {
  identity,
  identityInto,
  copyMatrix,
  copyMatrixInto,
  translate2,
  translate2Into,
  rotate2,
  rotate2Into,
  scale2,
  scale2Into,
  translate3,
  translate3Into,
  rotateX,
  rotateXInto,
  rotateY,
  rotateYInto,
  rotateZ,
  rotateZInto,
  rotateAxis,
  rotateAxisInto,
  scale3,
  scale3Into,
  multiply,
  multiplyInto,
  applyToPoint,
  applyToPointInto,
  invert,
  invertInto,
} from './matrix';
export { ARM_DEFAULTS, ARM_STEP_COUNT, ARM_STEP_IDS, armConstruction, armFactorInto, armMoves, armPointInto, armPoseInto } from './arm';
export { angleMarkInto, armHandlesInto, armStepsOf, turnDegrees } from './arm-view';
export type { AngleMark } from './arm-view';
export type { ArmFactor, ArmMoves, ArmParams, ArmPieceShape, ArmStep, ArmStepId } from './arm';
export {
  ROBOT_HAMMER_PARTS,
  ROBOT_HAMMER_POSE,
  ROBOT_HAMMER_SHAPES,
  findNode,
  localMatrixInto,
  nodesOf,
  robotHammer,
  sceneNode,
  setNodePose,
  traversal,
  worldTransforms,
  worldTransformsInto,
} from './scene-graph';
export { movedWorldsInto, transformMatrixInto } from './model-world';
export type { PartMove, RelativeTo, TransformOrder } from './model-world';
export type {
  ComposeOrder,
  NodePose,
  PartShape,
  RobotHammerPart,
  SceneNode,
  SceneNodeSpec,
  StackFrame,
  TraversalEvent,
  TraversalOptions,
  Vec3,
} from './scene-graph';
export {
  INTERPOLATIONS,
  checkTrack,
  frameCount,
  frameTime,
  inbetweenCount,
  keyFrames,
  keyIndexAt,
  sampleTrack,
  sampleTrackInto,
  snapToFrame,
  trackPolylineInto,
  segmentSlopesInto,
  bezierHandlesInto,
} from './keyframes';
export type { BezierHandle, Interpolation, KeyValue, Keyframe, Track } from './keyframes';
export { formatTrack, parseTrack, trackProblemText } from './keyframes-text';
export type { TrackProblem, TrackTextLimits } from './keyframes-text';
export { EASE_BEZIER, EASE_PRESETS, HANDLE_TYPES, autoSlope, derivedHandleInto, handleTypeOf, isDerivedHandle, snapAngleInto, snapToStep, tcbTangentsInto } from './key-handles';
export type { EasePreset, HandleType } from './key-handles';
export { linearSpline } from './linear-spline';
export { MAX_SYSTEM_SIZE, factorLinearSystem, invertMatrix, residualInto, residualTolerance, solveInto, solveLinearSystem } from './linear-system';
export type { LinearFactor, LinearSolution } from './linear-system';
export { cubicConstraintRow, solveCubicConstraints } from './cubic-constraints';
export type { CubicConstraint, CubicConstraintKind } from './cubic-constraints';
export { EXPRESSION_LIMITS, expressionToTex, knownNames, parseExpression } from './expression';
export type { ExprNode, ExpressionError, ExpressionErrorCode, FunctionName, ParseOptions, ParsedExpression } from './expression';
export { bezierPath } from './bezier-path';
export { NET_SIZE, patchPoint, patchDerivative, patchNormal, patchGridInto, patchIsoCurveInto, gridIndices, c1SeamRow, patchSeam } from './patch';
export type { SeamReport } from './patch';
export { EASINGS, easing } from './easing';
export type { Easing, EasingName } from './easing';
export { pathTiming } from './timing';
export type { PathTiming, PathTimingOptions, TimingKind } from './timing';
export { bankFramesInto, checkRollKeys, rollAngle, rollAnglesInto, sortRollKeys } from './banking';
export type { RollKey } from './banking';
export { directionsInto, headingAt, magnitudesInto, segmentOf, segmentSampleInto, stepFrameTime, stepSeriesInto } from './series';
/** The joint of two cubic Bezier segments P0…P3 | P4…P7: `bezierJoint.closed(P3, P4)`, `movePoint`, `derivativesInto`, `combEdgeInto`. */
export * as bezierJoint from './joint';
/** Edits of a number keyframe track, each a new track or null: `trackEdit.moveKey`, `moveTangent`, `insertKey`, `deleteKey`, … */
export * as trackEdit from './key-edit';
export { armPathInto, armPoseAtInto } from './arm-track';
export type { ArmSamples } from './arm-track';
export { angleAboutAxis, binormalFlips, countFlips, finiteExtent, firstNormalInto, nearestFramed, nearestSample, niceEnd, osculatingCircleInto, perpendicularInto, ridingCameraInto, spreadSamplesInto } from './curve-framing';
export type { RidingCamera } from './curve-framing';
export { formatRollKeys, freePercent, movedRollKey, parseRollKeys, rollKeysProblem } from './roll-keys';
export { bankByKeysInto, withRollKeyAt } from './bank-by-keys';
export {
  sampleBezierInto,
  sampleIntervalInto,
  samplePowerCubicInto,
  samplePlaneCurveInto,
  unitArcInto,
  segmentRuns,
  increasingBy,
  smallestGap,
  snapBetween,
  compactNumber,
  texPiMultiple,
  catmullRomSegmentCount,
  sequencePointIndex,
  signGridInto,
  axisTicksInto,
  wrappedRunInto,
} from './curve-parts';
export { samePoints, c1SeamNets, gridIsoLinesInto, netPolylinesInto } from './patch-c1';
export { ellipseTrace, readPlaneCurve } from './plane-curve';
export type { EllipseTrace, PlaneCurve, PlaneCurveField, PlaneCurveLimits, PlaneCurveProblem, PlaneCurveReading, PlaneCurveTexts } from './plane-curve';
export { bezierPointCount, curveFacts, indexRuns, samplesInside } from './curve-facts';
export type { CurveFacts } from './curve-facts';
export { flattenInto, lerpNeighboursInto, sampleFlatBezierInto, splitFromLevelsInto, unflatten } from './bezier-flat';
export { formatPins, parsePins, powerCubicInto, solvePins } from './cubic-pins';
export type { Pin, PinLimits, PinSolution } from './cubic-pins';
export { bandScore } from './score';
export { CONTRAST_GRAPHIC, CONTRAST_LARGE_TEXT, CONTRAST_TEXT, contrastRatio, parseRgb, relativeLuminance } from './contrast';
