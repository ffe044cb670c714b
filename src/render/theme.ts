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
  /** Colour per lecture symbol: p0, p1, v0, v1 and the generic control points. */
  readonly symbol: Readonly<Record<'p0' | 'p1' | 'v0' | 'v1' | 'q' | 'control' | 'ghost', string>>;
  readonly curveWidth: number;
  readonly auxWidth: number;
  readonly gridWidth: number;
  /** Drawn radius of a handle disc, CSS px (the DOM hit target is larger, see HIT_RADIUS_PX). */
  readonly handleRadius: number;
}

export const DEFAULT_THEME: Theme = {
  name: 'default',
  background: '#ffffff',
  gridMajor: '#d9dde5',
  axis: '#9aa3b2',
  text: '#1d2430',
  muted: '#5b6576',
  curve: '#1d2430',
  cursor: '#c2410c',
  focus: '#2563eb',
  symbol: {
    p0: '#1d4ed8',
    p1: '#b91c1c',
    v0: '#0e7490',
    v1: '#a21caf',
    q: '#c2410c',
    control: '#475569',
    ghost: '#94a3b8',
  },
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
  },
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
