import { nearestParameter, type Spline } from '../core';
import type { HandleSpec, KeyStep } from './handles';

/**
 * The handle of a curve's point Q(u): dragging it moves u to the parameter of the curve's point nearest the
 * pointer; the arrow keys run `nudge` (a ParameterControl's). `point` is the array the widget keeps at Q(u).
 */
export function curveParameterHandle(o: {
  readonly name?: string;
  readonly label: string;
  readonly color: string;
  readonly layer?: number;
  readonly point: readonly number[];
  readonly curve: () => Spline;
  readonly set: (u: number) => void;
  readonly nudge: (dx: number, dy: number, step: KeyStep) => void;
  /** What the end of a move says ("Q(0.35) = (−0.90, 1.20)"); default: the label's name and the point. */
  readonly spoken?: () => string;
}): HandleSpec {
  const { label, color, layer, nudge, spoken } = o;
  return { name: o.name ?? 'q', label, color, layer, nudge, spoken, get: () => o.point, set: (p) => o.set(nearestParameter(o.curve(), p)) };
}
