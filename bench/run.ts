/**
 * `npm run bench`: the curve core side by side with three.js in one run.
 *   1. Sampling 4096 points of a 16-point Catmull-Rom: our sampleInto vs three's getPoint with a reused
 *      target vector (both writing the same Float32Array), plus the heap growth per sampleInto call.
 *   2. Arc length of that curve: our arcLength vs three's getLength() with arcLengthDivisions = 10000,
 *      both errors against an independent Romberg reference.
 *   3. Transformation matrices: multiplyInto / invertInto 4×4 vs three's Matrix4, the arm's pose and the
 *      robot hammer's world matrices (per drag / per frame work of those widgets), with heap growth.
 *   4. Curve framing on the same curve: 4096 frames (sampling points and tangents + double reflection)
 *      vs three's computeFrenetFrames(4095); re-sweeping a 4096 × 8 tube into existing buffers vs
 *      constructing three's TubeGeometry(curve, 4095, r, 8); the 4096-sample ribbon update; heap per
 *      call of each; and the twist error on a helix at 1000 samples against the closed form −τ·s.
 * Times are medians over several timed batches after a warm-up. Ends with one JSON line (name → number).
 */
import { performance } from 'node:perf_hooks';
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import { CatmullRomCurve3, Curve, Matrix4, TubeGeometry, Vector3 } from 'three';
import {
  arcLength,
  ARM_DEFAULTS,
  armPoseInto,
  bSpline,
  catmullRom,
  hermiteSpline,
  identity,
  invertInto,
  multiply,
  multiplyInto,
  parallelTransportFramesInto,
  ribbonInto,
  robotHammer,
  rotateAxis,
  rotationMinimizingFramesInto,
  scale3,
  seededRandom,
  translate3,
  tubeInto,
  worldTransformsInto,
} from '../src/core';
import type { Spline } from '../src/core';
import { referenceCatmullRomLength } from './reference';

setFlagsFromString('--expose-gc');
const gc = runInNewContext('gc') as () => void;

const results: Record<string, number> = {};
let sink = 0; // consumed results, so no benchmarked work can be optimised away

/** Median time per call in µs: warm up, size a batch to ~25 ms, then time `runs` batches. */
function timeUs(fn: () => void, runs = 9): number {
  const warmEnd = performance.now() + 150;
  let calls = 0;
  while (performance.now() < warmEnd) {
    fn();
    calls++;
  }
  const batch = Math.max(1, Math.round((calls / 150) * 25));
  const samples: number[] = [];
  for (let r = 0; r < runs; r++) {
    const t0 = performance.now();
    for (let i = 0; i < batch; i++) fn();
    samples.push(((performance.now() - t0) * 1000) / batch);
  }
  samples.sort((a, b) => a - b);
  return samples[runs >> 1];
}

/**
 * Heap growth in bytes per call over `calls` calls, after a full GC, minus the growth of the same
 * measurement with 0 calls (the bookkeeping of gc/memoryUsage itself). fn must be warm. The least of
 * 3 tries, since a background allocation (e.g. a timer) can land in one of them.
 */
function heapBytesPerCall(fn: () => void, calls: number): number {
  const grow = (count: number) => {
    gc();
    const before = process.memoryUsage().heapUsed;
    for (let i = 0; i < count; i++) fn();
    return process.memoryUsage().heapUsed - before;
  };
  const tries = [0, 1, 2].map(() => (grow(calls) - grow(0)) / calls);
  return Math.max(0, Math.min(...tries));
}

/**
 * Warm fn until V8 has had the chance to optimise it, then take heapBytesPerCall twice and keep the
 * second: the first measurement after a timing run still sees a one-time ~100 KB of V8's own (it
 * reads ~200 B/call over 500 calls, then 0 at 100, 500 or 3000 calls), not the function's.
 */
function steadyHeapBytesPerCall(fn: () => void, calls: number): number {
  const end = performance.now() + 150;
  while (performance.now() < end) fn();
  heapBytesPerCall(fn, calls);
  return heapBytesPerCall(fn, calls);
}

// 16 points on a wobbly 3D path, deterministic (the core's seeded mulberry32).
function makePoints(seed: number, n: number): number[][] {
  const rand = seededRandom(seed);
  return Array.from({ length: n }, (_, i) => [i - n / 2 + rand(), 6 * Math.sin(i * 0.9) + rand(), 4 * Math.cos(i * 0.7) + rand()]);
}

const POINTS = makePoints(2024, 16);
const N = 4096;
const rows: string[][] = [];
const fmt = (x: number, digits = 3) => (Math.abs(x) >= 1e4 || (Math.abs(x) < 1e-2 && x !== 0) ? x.toExponential(digits - 1) : x.toPrecision(digits));

for (const [label, alpha, type] of [['uniform', 0, 'catmullrom'], ['centripetal', 0.5, 'centripetal']] as const) {
  const ours: Spline = catmullRom(POINTS, { alpha, ends: 'reflect' });
  const theirs = new CatmullRomCurve3(POINTS.map((p) => new Vector3(...p)), false, type, 0.5);

  // --- 1. sampling 4096 points ---
  const bufOurs = new Float32Array(3 * N), bufThree = new Float32Array(3 * N);
  const target = new Vector3();
  const sampleOurs = () => {
    ours.sampleInto(bufOurs, N);
    sink += bufOurs[7];
  };
  const sampleThree = () => {
    for (let k = 0; k < N; k++) {
      theirs.getPoint(k / (N - 1), target);
      bufThree[3 * k] = target.x;
      bufThree[3 * k + 1] = target.y;
      bufThree[3 * k + 2] = target.z;
    }
    sink += bufThree[7];
  };
  const tOurs = timeUs(sampleOurs), tThree = timeUs(sampleThree);
  let maxDiff = 0;
  for (let i = 0; i < bufOurs.length; i++) maxDiff = Math.max(maxDiff, Math.abs(bufOurs[i] - bufThree[i]));
  // Heap growth of sampleInto alone (no bench bookkeeping in the loop).
  const sampleOnly = () => ours.sampleInto(bufOurs, N);
  sampleOnly();
  const heap = heapBytesPerCall(sampleOnly, 2000);
  rows.push([`sample ${N} pts (${label})`, fmt(tOurs), fmt(tThree), fmt(tThree / tOurs) + '×', `max |Δ| vs three ${fmt(maxDiff)}; heap +${fmt(heap)} B/call`]);
  results[`sample_${label}_ours_us`] = tOurs;
  results[`sample_${label}_three_us`] = tThree;
  results[`sample_${label}_speedup`] = tThree / tOurs;
  results[`sample_${label}_max_diff_vs_three`] = maxDiff;
  results[`sample_${label}_heap_bytes_per_call`] = heap;

  // --- 2. arc length ---
  const reference = referenceCatmullRomLength(POINTS, alpha);
  let lengthOurs = 0, lengthThree = 0;
  const lenOurs = () => {
    lengthOurs = arcLength(ours).length;
    sink += lengthOurs;
  };
  theirs.arcLengthDivisions = 10000;
  const lenThree = () => {
    theirs.updateArcLengths(); // recomputes the 10000-chord table (getLength alone would hit the cache)
    lengthThree = theirs.getLength();
    sink += lengthThree;
  };
  const aOurs = timeUs(lenOurs), aThree = timeUs(lenThree, 7);
  const errOurs = Math.abs(lengthOurs - reference), errThree = Math.abs(lengthThree - reference);
  rows.push([
    `arc length (${label})`,
    fmt(aOurs),
    fmt(aThree),
    fmt(aThree / aOurs) + '×',
    `ref ${reference.toPrecision(15)}; err ours ${fmt(errOurs)} (rel ${fmt(errOurs / reference)}), three ${fmt(errThree)} (rel ${fmt(errThree / reference)})`,
  ]);
  results[`arclength_${label}_ours_us`] = aOurs;
  results[`arclength_${label}_three_us`] = aThree;
  results[`arclength_${label}_speedup`] = aThree / aOurs;
  results[`arclength_${label}_reference`] = reference;
  results[`arclength_${label}_ours_abs_error`] = errOurs;
  results[`arclength_${label}_ours_rel_error`] = errOurs / reference;
  results[`arclength_${label}_three_abs_error`] = errThree;
  results[`arclength_${label}_three_rel_error`] = errThree / reference;

  // --- single evaluations (context for the widgets) ---
  const out = [0, 0, 0];
  let u = 0;
  const pointOurs = () => {
    u = u >= 14.9 ? 0 : u + 0.0137;
    ours.point(u, out);
    sink += out[0];
  };
  let t = 0;
  const pointThree = () => {
    t = t >= 0.99 ? 0 : t + 0.0137 / 15;
    theirs.getPoint(t, target);
    sink += target.x;
  };
  const pOurs = timeUs(pointOurs), pThree = timeUs(pointThree);
  const pointOnly = () => ours.point(7.3, out);
  pointOnly();
  const pointHeap = heapBytesPerCall(pointOnly, 100000);
  rows.push([`one point (${label})`, fmt(pOurs), fmt(pThree), fmt(pThree / pOurs) + '×', `point(u, out) vs getPoint(t, target); heap +${fmt(pointHeap)} B/call`]);
  results[`point_${label}_ours_us`] = pOurs;
  results[`point_${label}_three_us`] = pThree;
  results[`point_${label}_heap_bytes_per_call`] = pointHeap;

  // --- constant-speed queries (what an animation calls per frame) ---
  const table = arcLength(ours);
  let s = 0;
  const uAtOnce = () => {
    s = s >= table.length ? 0 : s + 0.377;
    sink += table.uAt(s);
  };
  const tUAt = timeUs(uAtOnce);
  const uAtOnly = () => table.uAt(31.4);
  const distOnly = () => table.distanceAt(7.3);
  uAtOnly();
  distOnly();
  const uAtHeap = heapBytesPerCall(uAtOnly, 20000);
  const distHeap = heapBytesPerCall(distOnly, 20000);
  rows.push([`uAt(distance) (${label})`, fmt(tUAt), '—', '—', `heap +${fmt(uAtHeap)} B/call; distanceAt heap +${fmt(distHeap)} B/call`]);
  results[`uat_${label}_ours_us`] = tUAt;
  results[`uat_${label}_heap_bytes_per_call`] = uAtHeap;
  results[`distanceat_${label}_heap_bytes_per_call`] = distHeap;
}

// The Hermite widget's drag loop: build one segment, sample 256 points.
const drag = new Float32Array(3 * 256);
let wiggle = 0;
const dragOnce = () => {
  wiggle = (wiggle + 0.01) % 1;
  hermiteSpline([[0, 0, 0], [4, 1, wiggle]], [[3, 3, 0], [2, -4, 1]]).sampleInto(drag, 256);
  sink += drag[5];
};
const tDrag = timeUs(dragOnce);
rows.push(['hermiteSpline + sampleInto 256', fmt(tDrag), '—', '—', 'per drag event in the Hermite widget']);
results.hermite_drag_us = tDrag;

// Transformation matrices (row-major number[][]) against three's Matrix4 (column-major Float32Array-like).
const MA = multiply(translate3(1, 2, 3), rotateAxis([1, 2, 3], 0.7), scale3(2, 1, 0.5));
const MB = multiply(rotateAxis([0, 1, 0], -0.4), translate3(-1, 0.5, 2));
const MO = identity(4);
const TA = new Matrix4().set(...(MA.flat() as Parameters<Matrix4['set']>));
const TB = new Matrix4().set(...(MB.flat() as Parameters<Matrix4['set']>));
const TO = new Matrix4();
const mulOurs = () => {
  multiplyInto(MO, MA, MB);
  sink += MO[0][3];
};
const mulThree = () => {
  TO.multiplyMatrices(TA, TB);
  sink += TO.elements[12];
};
const tMulOurs = timeUs(mulOurs), tMulThree = timeUs(mulThree);
const mulOnly = () => multiplyInto(MO, MA, MB);
mulOnly();
const mulHeap = heapBytesPerCall(mulOnly, 100000);
rows.push(['multiplyInto 4×4', fmt(tMulOurs), fmt(tMulThree), fmt(tMulThree / tMulOurs) + '×', `validated inputs, scratch buffer; heap +${fmt(mulHeap)} B/call`]);
const invOurs = () => {
  invertInto(MO, MA);
  sink += MO[0][3];
};
const invThree = () => {
  TO.copy(TA).invert();
  sink += TO.elements[12];
};
const tInvOurs = timeUs(invOurs), tInvThree = timeUs(invThree);
const invOnly = () => invertInto(MO, MA);
invOnly();
const invHeap = heapBytesPerCall(invOnly, 100000);
rows.push(['invertInto 4×4', fmt(tInvOurs), fmt(tInvThree), fmt(tInvThree / tInvOurs) + '×', `Gauss–Jordan (any size) vs three's cofactors; heap +${fmt(invHeap)} B/call`]);
results.multiply4_ours_us = tMulOurs;
results.multiply4_three_us = tMulThree;
results.multiply4_heap_bytes_per_call = mulHeap;
results.invert4_ours_us = tInvOurs;
results.invert4_three_us = tInvThree;
results.invert4_heap_bytes_per_call = invHeap;

// The arm widget per drag move (the pose at step 7) and the robot hammer's world matrices per frame.
const armA = identity(3), armB = identity(3);
const armParams = { ...ARM_DEFAULTS, S: [-3.5, -1.5] };
const armOnce = () => {
  armParams.S[0] = armParams.S[0] > 0 ? -3.5 : armParams.S[0] + 0.01;
  armPoseInto(armA, armB, armParams, 6);
  sink += armA[0][2];
};
const tArm = timeUs(armOnce);
const armOnly = () => armPoseInto(armA, armB, armParams, 6);
armOnly();
const armHeap = heapBytesPerCall(armOnly, 100000);
rows.push(['armPoseInto (step 7)', fmt(tArm), '—', '—', `per drag event in the arm widget; heap +${fmt(armHeap)} B/call`]);
const hammer = robotHammer();
const worlds = worldTransformsInto(new Map(), hammer);
const worldOnce = () => {
  worldTransformsInto(worlds, hammer);
  sink += worlds.get('hammer')![0][3];
};
const tWorld = timeUs(worldOnce);
const worldOnly = () => worldTransformsInto(worlds, hammer);
const worldHeap = heapBytesPerCall(worldOnly, 100000);
rows.push(['worldTransformsInto (hammer)', fmt(tWorld), '—', '—', `4 nodes, reused map; heap +${fmt(worldHeap)} B/call`]);
results.arm_pose_us = tArm;
results.arm_pose_heap_bytes_per_call = armHeap;
results.hammer_worlds_us = tWorld;
results.hammer_worlds_heap_bytes_per_call = worldHeap;

// --- 4. curve framing (the ribbon widget's per-drag work) ---
{
  const ours = catmullRom(POINTS, { alpha: 0, ends: 'reflect' });
  const theirs = new CatmullRomCurve3(POINTS.map((p) => new Vector3(...p)), false, 'catmullrom', 0.5);
  const pos = new Float32Array(3 * N), tan = new Float32Array(3 * N), nor = new Float32Array(3 * N);
  const r0 = [0, 0, 0];
  /** r0 ⊥ the first tangent, as a widget picks it per drag (no allocation: r0 is reused). */
  const startNormal = () => {
    // T × ŷ = (−z, 0, x), normalised; the curve's first tangent is not vertical. (Math.hypot allocates.)
    const len = Math.sqrt(tan[0] * tan[0] + tan[2] * tan[2]);
    r0[0] = -tan[2] / len; r0[1] = 0; r0[2] = tan[0] / len;
  };
  // The work alone (heap is measured on these: `sink += x` stores a boxed double in a closure slot).
  const framesOnly = () => {
    ours.sampleInto(pos, N);
    ours.sampleInto(tan, N, 1);
    startNormal();
    rotationMinimizingFramesInto(nor, pos, tan, r0);
  };
  const framesOurs = () => {
    framesOnly();
    sink += nor[7];
  };
  const framesThree = () => {
    const f = theirs.computeFrenetFrames(N - 1, false);
    sink += f.normals[7].x;
  };
  const fOurs = timeUs(framesOurs);
  // Heap before three's run: right after it, its garbage is still being finalised.
  const framesHeap = steadyHeapBytesPerCall(framesOnly, 500);
  const fThree = timeUs(framesThree, 7);
  rows.push([`frames ${N} (sample + double reflection)`, fmt(fOurs), fmt(fThree), fmt(fThree / fOurs) + '×', `vs computeFrenetFrames(${N - 1}); heap +${fmt(framesHeap)} B/call`]);
  results.frames_4096_ours_us = fOurs;
  results.frames_4096_three_us = fThree;
  results.frames_4096_speedup = fThree / fOurs;
  results.frames_4096_heap_bytes_per_call = framesHeap;

  const SIDES = 8, RADIUS = 0.15;
  const tubePos = new Float32Array(3 * SIDES * N), tubeNor = new Float32Array(3 * SIDES * N);
  const tubeOnly = () => {
    framesOnly();
    tubeInto(tubePos, tubeNor, pos, tan, nor, RADIUS, SIDES);
  };
  const tubeOurs = () => {
    tubeOnly();
    sink += tubePos[11];
  };
  const tubeThree = () => {
    const g = new TubeGeometry(theirs, N - 1, RADIUS, SIDES, false);
    sink += g.attributes.position.array[11];
  };
  const tOurs = timeUs(tubeOurs);
  const tubeHeap = steadyHeapBytesPerCall(tubeOnly, 300);
  const tThree = timeUs(tubeThree, 5);
  rows.push([`tube ${N} × ${SIDES} re-sweep`, fmt(tOurs), fmt(tThree), fmt(tThree / tOurs) + '×', `into existing buffers vs new TubeGeometry(curve, ${N - 1}, r, ${SIDES}); heap +${fmt(tubeHeap)} B/call`]);
  results.tube_resweep_ours_us = tOurs;
  results.tube_three_construct_us = tThree;
  results.tube_speedup = tThree / tOurs;
  results.tube_resweep_heap_bytes_per_call = tubeHeap;

  const ribPos = new Float32Array(6 * N), ribNor = new Float32Array(6 * N);
  const ribbonOnly = () => {
    framesOnly();
    ribbonInto(ribPos, ribNor, pos, tan, nor, 0.3);
  };
  const ribbonOurs = () => {
    ribbonOnly();
    sink += ribPos[11];
  };
  const rOurs = timeUs(ribbonOurs);
  const ribbonHeap = steadyHeapBytesPerCall(ribbonOnly, 300);
  // A whole drag step as the ribbon widget does it: a new B-spline from the moved control points, then the re-sweep.
  const control = makePoints(77, 9);
  let jiggle = 0;
  const dragRibbon = () => {
    jiggle = (jiggle + 0.013) % 1;
    control[4][1] = jiggle;
    const s = bSpline(control);
    s.sampleInto(pos, N);
    s.sampleInto(tan, N, 1);
    startNormal();
    rotationMinimizingFramesInto(nor, pos, tan, r0);
    ribbonInto(ribPos, ribNor, pos, tan, nor, 0.3);
    sink += ribPos[5];
  };
  const dOurs = timeUs(dragRibbon);
  const dragHeap = steadyHeapBytesPerCall(dragRibbon, 300);
  rows.push([`ribbon ${N} update`, fmt(rOurs), '—', '—', `sample + frames + 2 vertices per sample; heap +${fmt(ribbonHeap)} B/call`]);
  rows.push([`ribbon drag (bSpline + update)`, fmt(dOurs), '—', '—', `a new 9-point B-spline per move; heap +${fmt(dragHeap)} B/call (the spline's coefficients)`]);
  results.ribbon_update_us = rOurs;
  results.ribbon_update_heap_bytes_per_call = ribbonHeap;
  results.ribbon_drag_us = dOurs;
  results.ribbon_drag_heap_bytes_per_call = dragHeap;

  // Helix (a cos θ, a sin θ, bθ) over 3 turns at 1000 samples: the angle from the Frenet normal to the
  // frame's normal must be −τ·s (closed form); three's frames must match their own start.
  const A = 2, B = 0.5, TURNS = 3, M = 1000;
  const C = Math.hypot(A, B), TAU = B / (A * A + B * B);
  class Helix extends Curve<Vector3> {
    constructor() {
      super(); // Curve's own constructor is protected
    }
    override getPoint(t: number, target = new Vector3()): Vector3 {
      const th = 2 * Math.PI * TURNS * t;
      return target.set(A * Math.cos(th), A * Math.sin(th), B * th);
    }
  }
  const hp = new Float64Array(3 * M), ht = new Float64Array(3 * M);
  const frenetAt = (i: number) => {
    const th = (2 * Math.PI * TURNS * i) / (M - 1);
    return { th, T: [(-A * Math.sin(th)) / C, (A * Math.cos(th)) / C, B / C], N: [-Math.cos(th), -Math.sin(th), 0] };
  };
  for (let i = 0; i < M; i++) {
    const { th, T } = frenetAt(i);
    hp.set([A * Math.cos(th), A * Math.sin(th), B * th], 3 * i);
    ht.set(T, 3 * i);
  }
  const angleFromN = (i: number, v: ArrayLike<number>) => {
    const { T, N: n } = frenetAt(i);
    const cx = n[1] * v[2] - n[2] * v[1], cy = n[2] * v[0] - n[0] * v[2], cz = n[0] * v[1] - n[1] * v[0];
    return Math.atan2(cx * T[0] + cy * T[1] + cz * T[2], n[0] * v[0] + n[1] * v[1] + n[2] * v[2]);
  };
  const twistError = (normalAt: (i: number) => ArrayLike<number>) => {
    const start = angleFromN(0, normalAt(0));
    let worst = 0;
    for (let i = 0; i < M; i++) {
      let e = angleFromN(i, normalAt(i)) - start + TAU * C * frenetAt(i).th;
      e -= 2 * Math.PI * Math.round(e / (2 * Math.PI));
      worst = Math.max(worst, Math.abs(e));
    }
    return worst;
  };
  const rmf = rotationMinimizingFramesInto(new Float64Array(3 * M), hp, ht, frenetAt(0).N);
  const hm = parallelTransportFramesInto(new Float64Array(3 * M), ht, frenetAt(0).N);
  const threeFrames = new Helix().computeFrenetFrames(M - 1, false);
  const errOurs = twistError((i) => rmf.subarray(3 * i, 3 * i + 3));
  const errHM = twistError((i) => hm.subarray(3 * i, 3 * i + 3));
  const errThree = twistError((i) => threeFrames.normals[i].toArray());
  rows.push([`helix twist error, ${M} samples`, '—', '—', fmt(errThree / errOurs) + '×', `max |angle(N, V) + τs| over 3 turns: ours (double reflection) ${fmt(errOurs)} rad, Hanson–Ma ${fmt(errHM)}, three ${fmt(errThree)}`]);
  results.helix_twist_error_ours_rad = errOurs;
  results.helix_twist_error_hanson_ma_rad = errHM;
  results.helix_twist_error_three_rad = errThree;
}

// A control for the heap measurement: one array per point must show up (~tens of bytes per point).
const spline = catmullRom(POINTS);
const allocating = () => {
  for (let k = 0; k < N; k++) sink += spline.point((k * 15) / (N - 1))[0];
};
allocating();
const controlHeap = heapBytesPerCall(allocating, 20);
results.control_allocating_heap_bytes_per_call = controlHeap;
// A second control: any non-inlined call returning a fractional number boxes it (a 16-byte HeapNumber);
// uAt and distanceAt return numbers, so this is their floor.
let x = 0.5;
const returnsDouble = (y: number) => y * 1.0000001;
const boxing = () => {
  x = returnsDouble(x) - x + 0.5;
};
for (let i = 0; i < 1e5; i++) boxing();
const boxingHeap = heapBytesPerCall(boxing, 20000);
results.control_double_return_heap_bytes_per_call = boxingHeap;

const met =
  results.sample_uniform_speedup >= 10 &&
  results.sample_centripetal_speedup >= 10 &&
  results.arclength_uniform_speedup > 1 &&
  results.arclength_centripetal_speedup > 1 &&
  results.arclength_uniform_ours_abs_error < results.arclength_uniform_three_abs_error &&
  results.arclength_centripetal_ours_abs_error < results.arclength_centripetal_three_abs_error &&
  results.arclength_uniform_ours_rel_error <= 1e-9 &&
  results.arclength_centripetal_ours_rel_error <= 1e-9 &&
  Math.abs(results.sample_uniform_heap_bytes_per_call) < 1 &&
  Math.abs(results.sample_centripetal_heap_bytes_per_call) < 1 &&
  results.frames_4096_speedup >= 10 &&
  results.tube_speedup >= 20 &&
  results.helix_twist_error_ours_rad <= 1e-8 &&
  results.frames_4096_heap_bytes_per_call < 1 &&
  results.tube_resweep_heap_bytes_per_call < 1 &&
  results.ribbon_update_heap_bytes_per_call < 1;
results.targets_met = met ? 1 : 0;

// --- report ---
const header = ['benchmark', 'ours µs', 'three µs', 'three/ours', 'notes'];
const widths = header.map((h, i) => Math.max(h.length, ...rows.map((r) => r[i].length)));
const line = (cells: string[]) => cells.map((c, i) => (i === 0 || i === 4 ? c.padEnd(widths[i]) : c.padStart(widths[i]))).join('  ');
console.log(`Inbetween curve core vs three.js ${'(node ' + process.version + ')'}`);
console.log(line(header));
console.log(widths.map((w) => '─'.repeat(w)).join('  '));
for (const r of rows) console.log(line(r));
console.log(`heap control (allocating point(u) × ${N}): +${fmt(controlHeap)} B/call, so the sampleInto figure can see allocation`);
console.log(`heap control (a call returning a double, boxed by V8): +${fmt(boxingHeap)} B/call — the floor for uAt/distanceAt`);
console.log(
  `targets (sampling ≥ 10×, zero heap growth; arc length faster, more accurate, ≤ 1e-9 relative; frames ≥ 10×, tube ≥ 20×, helix twist ≤ 1e-8 rad, re-sweeps allocate nothing): ${met ? 'met' : 'NOT MET'}` +
    ` (checksum ${Number.isFinite(sink) ? 'ok' : 'bad'})`,
);
console.log(JSON.stringify(results));
