/**
 * The lecture's four curves of the curve-framing widgets (frenet, parallel-transport, ribbon): plain data, apart from
 * the curve editor (curve-editor-3d.ts) so that a widget's schema and tasks load without the editor.
 */
export type CurvePresetId = 'helix' | 's-curve' | 'straight' | 'trefoil';

export interface CurvePreset {
  readonly id: CurvePresetId;
  readonly points: readonly (readonly number[])[];
  readonly closed: boolean;
}

const round2 = (x: number) => Math.round(x * 100) / 100;

/** Control points of the presets (world units, y up; the floor grid is y = 0). */
export const CURVE_PRESETS: Readonly<Record<CurvePresetId, CurvePreset>> = {
  // Two right-handed turns about the vertical axis (τ > 0), 6 control points per turn: κ and τ nearly constant.
  helix: {
    id: 'helix',
    closed: false,
    points: Array.from({ length: 13 }, (_, i) => [round2(2.3 * Math.cos((i * Math.PI) / 3)), round2(0.4 + 0.25 * i), round2(-2.3 * Math.sin((i * Math.PI) / 3))]),
  },
  // Planar (y = 1) and point-symmetric about (0, 1, 0): one inflection, at the middle of the curve. It
  // turns left first, so the Frenet binormal starts up (+y) and flips down at the inflection.
  's-curve': {
    id: 's-curve',
    closed: false,
    points: [[-4.5, 1, -0.5], [-3.2, 1, 1.8], [-1.2, 1, 2], [1.2, 1, -2], [3.2, 1, -1.8], [4.5, 1, 0.5]],
  },
  // P2…P5 collinear and evenly spaced: the segment u ∈ [2, 3] is a straight line (Q'' = 0).
  straight: {
    id: 'straight',
    closed: false,
    points: [[-4.5, 0.6, -2], [-3, 2.6, -1.2], [-1.5, 1.5, 0], [-0.5, 1.5, 0], [0.5, 1.5, 0], [1.5, 1.5, 0], [3, 2.6, 1.2], [4.2, 0.8, 2.2]],
  },
  // The trefoil (sin θ + 2 sin 2θ, cos θ − 2 cos 2θ, −sin 3θ), laid flat (its height is y), 15 points, closed.
  trefoil: {
    id: 'trefoil',
    closed: true,
    points: Array.from({ length: 15 }, (_, i) => {
      const th = (2 * Math.PI * i) / 15;
      return [round2(1.25 * (Math.sin(th) + 2 * Math.sin(2 * th))), round2(2 - 0.9 * Math.sin(3 * th)), round2(1.25 * (Math.cos(th) - 2 * Math.cos(2 * th) + 0.9))];
    }),
  },
};

export const PRESET_IDS: readonly CurvePresetId[] = ['helix', 's-curve', 'straight', 'trefoil'];
