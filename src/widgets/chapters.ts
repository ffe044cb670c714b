/**
 * The lecture's chapters in the order of the slides, each with the slide text a widget illustrates.
 * The lecture page shows every chapter that has at least one registered widget.
 */
export interface Chapter {
  readonly id: string;
  readonly title: string;
  /** Short paragraphs from the slides; `$…$` is TeX. */
  readonly text: readonly string[];
}

export const CHAPTERS = [
  { id: 'modeling', title: 'Modeling with transformations', text: ['Create elementary geometric objects, then rotate, translate and scale them until you define a model.'] },
  { id: 'hierarchy', title: 'Hierarchical transforms: an articulated arm', text: ['Shoulder position $S$, shoulder angle $\\beta$ and elbow angle $\\alpha$ are the parameters of the model; $a$, $b$ and $c$ are structural constants.'] },
  { id: 'scene-graph', title: 'Scene graph', text: ['Down the graph is a push operation, up the graph a pop operation.'] },
  { id: 'keyframing', title: 'Keyframing and linear interpolation', text: ['Given a set of points, what are the most reasonable points in between? Linear interpolation: $Q(t) = (1 - t)p_0 + t p_1$.'] },
  { id: 'parametric', title: 'Parametric curves', text: ['Define a continuous smooth curve passing through the data points: explicit, implicit or parametric form.'] },
  { id: 'cubic', title: 'Cubic curves and natural cubic curves', text: ['$\\mathbf{Q}(t) = \\mathbf{a}t^3 + \\mathbf{b}t^2 + \\mathbf{c}t + \\mathbf{d}$, $0 \\le t \\le 1$: four constraints determine a cubic.'] },
  { id: 'continuity', title: 'Splines and continuity', text: ['A spline is a curve that is piecewise-defined and is smooth at the places where the pieces connect: $C_0$, $C_1$.'] },
  {
    id: 'hermite',
    title: 'Hermite curves',
    text: [
      'A Hermite curve is a cubic curve determined by the endpoints $\\mathbf{p}_0$ and $\\mathbf{p}_1$ and the tangent vectors (velocities) $\\mathbf{v}_0$ and $\\mathbf{v}_1$ at the endpoints.',
      'The curve has the value $\\mathbf{Q}(0) = \\mathbf{p}_0$ at $t = 0$ and $\\mathbf{Q}(1) = \\mathbf{p}_1$ at $t = 1$; its derivative is $\\mathbf{v}_0$ at $t = 0$ and $\\mathbf{v}_1$ at $t = 1$. Solving for $\\mathbf{a}, \\mathbf{b}, \\mathbf{c}, \\mathbf{d}$ gives $\\mathbf{Q} = [t^3\\ t^2\\ t\\ 1] \\cdot M_H \\cdot [\\mathbf{p}_0\\ \\mathbf{p}_1\\ \\mathbf{v}_0\\ \\mathbf{v}_1]^T$.',
    ],
  },
  { id: 'bezier', title: 'Bezier curves', text: ['Variations of Hermite curves: the tangent vectors are specified indirectly by two intermediate points.'] },
  { id: 'bspline', title: 'B-splines', text: ['Piecewise cubics that approximate their control points and are $C^2$ at the joints.'] },
  { id: 'catmull-rom', title: 'Catmull-Rom splines', text: ['The tangent at point $P_i$ is half of the vector connecting $P_{i-1}$ to $P_{i+1}$.'] },
  { id: 'animation-paths', title: 'Parametric curves and animation of objects', text: ['Use the parameter $t$ of a curve $\\mathbf{Q}(t)$ to represent time in animation.'] },
  { id: 'surfaces', title: '3D modeling with spline surfaces', text: ['Spline patches built from curves in two directions.'] },
  { id: 'framing', title: 'Curve framing', text: ['Defining an orientation for every point of the curve: Frenet frames, parallel transport (Hanson and Ma 1995; the slide says “Hansen et al.”), torsion.'] },
] as const satisfies readonly Chapter[];

/** A chapter id: the registry's entries are checked against it, so a typo cannot hide a widget. */
export type ChapterId = (typeof CHAPTERS)[number]['id'];
