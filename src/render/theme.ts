import type { RobotHammerPart } from '../core/scene-graph';

/**
 * One theme object for every view: colours (CSS strings, used by WebGL and the DOM alike), line widths
 * in CSS px and handle sizes. The "projector" variant raises contrast and thickness for a lecture hall.
 */
export interface Theme {
  readonly name: 'default' | 'projector';
  readonly background: string;
  readonly gridMajor: string;
  readonly axis: string;
  readonly text: string;
  readonly muted: string;
  readonly curve: string;
  readonly cursor: string;
  readonly focus: string;
  /** The glow of a lit part (the one a traversal step draws). */
  readonly highlight: string;
  /**
   * Colour per lecture symbol: p0, p1, v0, v1, Q(t) and generic control points; the frame T, N, B (and the
   * transported normal V); the arm's S, α, β, its points a, b, c and pieces A (forearm) and B (upper arm).
   */
  readonly symbol: Readonly<Record<SymbolName, string>>;
  /** The robot hammer's parts (scene-graph, robot-hammer, transforms, keyframes widgets). */
  readonly hammerParts: Readonly<Record<RobotHammerPart, string>>;
  /** Control points P0…P10, each its own colour (index i for Pᵢ). */
  readonly controlPoints: readonly string[];
  /** De Casteljau levels 1…10 (index r − 1 for level r), each its own colour. */
  readonly levels: readonly string[];
  /** A diverging scale for signed values (torsion, curvature comb): negative, zero, positive. */
  readonly diverging: readonly [string, string, string];
  /** Fill of shaded regions (convex hull, implicit f < 0), as a CSS colour with alpha. */
  readonly shade: string;
  /** Fills of shaded surfaces: a first and a second patch (the surface widget's two patches). */
  readonly surfaces: readonly [string, string];
  readonly curveWidth: number;
  readonly auxWidth: number;
  readonly gridWidth: number;
  /** Drawn radius of a handle disc, CSS px (the DOM hit target is larger, see HIT_RADIUS_PX). */
  readonly handleRadius: number;
}

export type SymbolName =
  | 'p0' | 'p1' | 'v0' | 'v1' | 'q' | 'control' | 'ghost'
  | 'T' | 'N' | 'B' | 'V'
  | 'S' | 'alpha' | 'beta' | 'a' | 'b' | 'c' | 'forearm' | 'upperArm';

export const DEFAULT_THEME: Theme = {
  name: 'default',
  background: '#ffffff',
  gridMajor: '#d9dde5',
  axis: '#88909e',
  text: '#1d2430',
  muted: '#5b6576',
  curve: '#1d2430',
  cursor: '#c2410c',
  focus: '#2563eb',
  highlight: '#facc15',
  symbol: {
    p0: '#1d4ed8',
    p1: '#b91c1c',
    v0: '#0e7490',
    v1: '#a21caf',
    q: '#c2410c',
    control: '#475569',
    ghost: '#8391a5',
    T: '#dc2626',
    N: '#15803d',
    B: '#2563eb',
    V: '#9333ea',
    S: '#0f766e',
    alpha: '#c2410c',
    beta: '#7c3aed',
    a: '#b45309',
    b: '#0369a1',
    c: '#be185d',
    forearm: '#d97706',
    upperArm: '#0284c7',
  },
  hammerParts: { base: '#64748b', lowerArm: '#2563eb', upperArm: '#16a34a', hammer: '#dc2626' },
  controlPoints: ['#1d4ed8', '#0e7490', '#15803d', '#a16207', '#b91c1c', '#a21caf', '#4338ca', '#0f766e', '#c2410c', '#be123c', '#475569'],
  levels: ['#64748b', '#0891b2', '#16a34a', '#a16207', '#ea580c', '#dc2626', '#db2777', '#9333ea', '#4f46e5', '#0284c7'],
  diverging: ['#2563eb', '#8d949e', '#dc2626'],
  shade: 'rgba(37, 99, 235, 0.10)',
  surfaces: ['#a9c8ea', '#c9d8a8'],
  curveWidth: 3.5,
  auxWidth: 2,
  gridWidth: 1,
  handleRadius: 8,
};

export const PROJECTOR_THEME: Theme = {
  ...DEFAULT_THEME,
  name: 'projector',
  gridMajor: '#b8bfcc',
  axis: '#4b5563',
  text: '#000000',
  muted: '#1f2937',
  curve: '#000000',
  symbol: {
    p0: '#0033cc',
    p1: '#cc0000',
    v0: '#006b7a',
    v1: '#8a008a',
    q: '#d04000',
    control: '#222222',
    ghost: '#6b7280',
    T: '#cc0000',
    N: '#007a00',
    B: '#0033cc',
    V: '#7a00b3',
    S: '#005f56',
    alpha: '#b33600',
    beta: '#5b00b3',
    a: '#8a4b00',
    b: '#00508f',
    c: '#a3004d',
    forearm: '#d97706',
    upperArm: '#0284c7',
  },
  hammerParts: { base: '#374151', lowerArm: '#0033cc', upperArm: '#006600', hammer: '#cc0000' },
  controlPoints: ['#0033cc', '#006b7a', '#006600', '#7a5c00', '#cc0000', '#8a008a', '#2e1f99', '#005f56', '#b33600', '#a3002d', '#222222'],
  levels: ['#334155', '#006b8f', '#007a00', '#8a6d00', '#c24100', '#cc0000', '#b3005c', '#7a00b3', '#2e1f99', '#00508f'],
  diverging: ['#0033cc', '#6b7280', '#cc0000'],
  shade: 'rgba(0, 51, 204, 0.14)',
  curveWidth: 6,
  auxWidth: 3.5,
  gridWidth: 1.5,
  handleRadius: 11,
};

/** Minimum radius of a handle's pointer target, CSS px (touch guidelines ask for ≥ 24 px). */
export const HIT_RADIUS_PX = 24;

export function themeByName(name: string | null | undefined): Theme {
  return name === 'projector' ? PROJECTOR_THEME : DEFAULT_THEME;
}
