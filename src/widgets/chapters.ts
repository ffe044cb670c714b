import type { Lang } from '../ui/i18n';

/**
 * The lecture's chapters in the order of the slides, each with its title and the slide text its widgets
 * illustrate, in every interface language. The lecture page shows every chapter that has at least one
 * registered widget (and the summary, which has none).
 */
export interface ChapterText {
  readonly title: string;
  /** Short paragraphs from the slides; `$…$` is TeX. */
  readonly text: readonly string[];
}

export interface Chapter {
  readonly id: string;
  readonly en: ChapterText;
  readonly pl: ChapterText;
}

export const CHAPTERS = [
  {
    id: 'modeling',
    en: { title: 'Modeling with transformations', text: ['Create elementary geometric objects, then rotate, translate and scale them until you define a model. But individual parts do not move in a constrained way to each other: to express kinematics we need to parametrize the model.'] },
    pl: { title: 'Modelowanie za pomocą przekształceń', text: ['Tworzymy elementarne obiekty geometryczne, a następnie obracamy, przesuwamy i skalujemy je, aż powstanie model. Poszczególne części nie poruszają się jednak względem siebie w sposób związany: aby wyrazić kinematykę, model trzeba sparametryzować.'] },
  },
  {
    id: 'model-world',
    en: { title: 'Model → world', text: ['Position and orient the robot hammer in world space: transform each part independently relative to the origin, or every object relative to its parent.'] },
    pl: { title: 'Model → świat', text: ['Umieszczamy i orientujemy młot robota w przestrzeni świata: każdą część przekształcamy niezależnie względem początku układu albo każdy obiekt względem jego rodzica.'] },
  },
  {
    id: 'hierarchy',
    en: { title: 'Hierarchical transforms: an articulated arm', text: ['Shoulder position $S$, shoulder angle $\\beta$ and elbow angle $\\alpha$ are the parameters of the model; $a$, $b$ and $c$ are structural constants.'] },
    pl: { title: 'Przekształcenia hierarchiczne: ramię przegubowe', text: ['Położenie barku $S$, kąt barku $\\beta$ i kąt łokcia $\\alpha$ są parametrami modelu; $a$, $b$ i $c$ są stałymi konstrukcyjnymi.'] },
  },
  {
    id: 'scene-graph',
    en: { title: 'Scene graph', text: ['Model the scene graph as a stack: down the graph is a push operation, up the graph a pop operation.'] },
    pl: { title: 'Graf sceny', text: ['Graf sceny modelujemy jako stos: zejście w dół grafu to operacja push, powrót w górę to pop.'] },
  },
  {
    id: 'keyframing',
    en: { title: 'Keyframing and linear interpolation', text: ['A 60 s animation at 30 frames per second is 1800 frames; with 6 key frames the keyframe system must generate 1794. Given a set of points, what are the most reasonable points in between? Linear interpolation: $Q(t) = (1 - t)p_0 + t p_1$.'] },
    pl: { title: 'Klatki kluczowe i interpolacja liniowa', text: ['Animacja 60 s przy 30 klatkach na sekundę to 1800 klatek; przy 6 klatkach kluczowych system musi wygenerować 1794. Mając zbiór punktów, jakie punkty pośrednie są najrozsądniejsze? Interpolacja liniowa: $Q(t) = (1 - t)p_0 + t p_1$.'] },
  },
  {
    id: 'parametric',
    en: { title: 'Parametric curves', text: ['Define a continuous smooth curve passing through the data points: explicit form $y = f(x)$, implicit form $f(x, y) = 0$, parametric form $x = f(t)$, $y = g(t)$.'] },
    pl: { title: 'Krzywe parametryczne', text: ['Definiujemy ciągłą, gładką krzywą przechodzącą przez punkty danych: postać jawna $y = f(x)$, uwikłana $f(x, y) = 0$, parametryczna $x = f(t)$, $y = g(t)$.'] },
  },
  {
    id: 'cubic',
    en: { title: 'Cubic curves and natural cubic curves', text: ['$\\mathbf{Q}(t) = \\mathbf{a}t^3 + \\mathbf{b}t^2 + \\mathbf{c}t + \\mathbf{d}$, $0 \\le t \\le 1$: four constraints determine a cubic.'] },
    pl: { title: 'Krzywe sześcienne i naturalne krzywe sześcienne', text: ['$\\mathbf{Q}(t) = \\mathbf{a}t^3 + \\mathbf{b}t^2 + \\mathbf{c}t + \\mathbf{d}$, $0 \\le t \\le 1$: cztery warunki wyznaczają krzywą sześcienną.'] },
  },
  {
    id: 'continuity',
    en: { title: 'Splines and continuity', text: ['A spline is a curve that is piecewise-defined and is smooth at the places where the pieces connect: $C_0$ (positions align), $C_1$ (positions and tangents align).'] },
    pl: { title: 'Splajny i ciągłość', text: ['Splajn to krzywa określona kawałkami, gładka w miejscach połączeń: $C_0$ (położenia się zgadzają), $C_1$ (położenia i styczne się zgadzają).'] },
  },
  {
    id: 'hermite',
    en: {
      title: 'Hermite curves',
      text: ['A Hermite curve is a cubic curve determined by the endpoints $\\mathbf{p}_0$ and $\\mathbf{p}_1$ and the tangent vectors (velocities) $\\mathbf{v}_0$ and $\\mathbf{v}_1$ at the endpoints.'],
    },
    pl: {
      title: 'Krzywe Hermite’a',
      text: ['Krzywa Hermite’a to krzywa sześcienna wyznaczona przez punkty końcowe $\\mathbf{p}_0$ i $\\mathbf{p}_1$ oraz wektory styczne (prędkości) $\\mathbf{v}_0$ i $\\mathbf{v}_1$ w tych punktach.'],
    },
  },
  {
    id: 'bezier',
    en: { title: 'Bezier curves', text: ['Variations of Hermite curves: the tangent vectors are specified indirectly by two intermediate points.'] },
    pl: { title: 'Krzywe Béziera', text: ['Odmiana krzywych Hermite’a: wektory styczne zadajemy pośrednio, przez dwa punkty pośrednie.'] },
  },
  {
    id: 'bspline',
    en: { title: 'B-splines', text: ['Piecewise cubics that approximate their control points and are $C^2$ at the joints: a Bezier curve of the 10th degree against a B-spline.'] },
    pl: { title: 'B-splajny', text: ['Kawałkami sześcienne krzywe, które przybliżają punkty kontrolne i są klasy $C^2$ w połączeniach: krzywa Béziera 10. stopnia wobec B-splajnu.'] },
  },
  {
    id: 'catmull-rom',
    en: { title: 'Catmull-Rom splines', text: ['The tangent at point $P_i$ is half of the vector connecting $P_{i-1}$ to $P_{i+1}$.'] },
    pl: { title: 'Splajny Catmulla-Roma', text: ['Styczna w punkcie $P_i$ to połowa wektora łączącego $P_{i-1}$ z $P_{i+1}$.'] },
  },
  {
    id: 'cubic-compare',
    en: { title: 'Parametric cubic curves: natural, Hermite, Bezier, Catmull-Rom', text: ['The same control polygon read by every cubic of the lecture: which points each passes through, how smooth it is at the joints, and how local its control is.'] },
    pl: { title: 'Parametryczne krzywe sześcienne: naturalne, Hermite’a, Béziera, Catmulla-Roma', text: ['Ten sam wielokąt kontrolny odczytany przez każdą krzywą sześcienną z wykładu: przez które punkty przechodzi, jak gładka jest w połączeniach i jak lokalne jest sterowanie.'] },
  },
  {
    id: 'animation-paths',
    en: { title: 'Parametric curves and animation of objects', text: ['Use the parameter $t$ of a curve $\\mathbf{Q}(t)$ to represent time in animation.'] },
    pl: { title: 'Krzywe parametryczne i animacja obiektów', text: ['Parametr $t$ krzywej $\\mathbf{Q}(t)$ reprezentuje czas w animacji.'] },
  },
  {
    id: 'surfaces',
    en: { title: '3D modeling with spline surfaces', text: ['Spline patches built from curves in two directions.'] },
    pl: { title: 'Modelowanie 3D powierzchniami splajnowymi', text: ['Płaty splajnowe zbudowane z krzywych w dwóch kierunkach.'] },
  },
  {
    id: 'framing',
    en: {
      title: 'Curve framing',
      text: ['Defining an orientation for every point of the curve — useful if the curve is the trajectory of a camera, or to clone objects onto the curve with smoothly varying orientations: Frenet frames, torsion, and parallel transport (Hanson and Ma 1995; the slide says “Hansen et al.”).'],
    },
    pl: {
      title: 'Ramki wzdłuż krzywej',
      text: ['Określenie orientacji w każdym punkcie krzywej — przydatne, gdy krzywa jest trajektorią kamery, albo by rozmieścić na krzywej kopie obiektów o płynnie zmiennej orientacji: ramki Freneta, skręcenie i transport równoległy (Hanson i Ma 1995; na slajdzie „Hansen et al.”).'],
    },
  },
  {
    id: 'summary',
    en: { title: 'Summary: animation', text: ['Forward kinematics — the scene graph. Keyframing — interpolation with parametric curves. Curve framing.'] },
    pl: { title: 'Podsumowanie: animacja', text: ['Kinematyka prosta — graf sceny. Klatki kluczowe — interpolacja krzywymi parametrycznymi. Ramki wzdłuż krzywej.'] },
  },
] as const satisfies readonly Chapter[];

/** A chapter id: the registry's entries are checked against it, so a typo cannot hide a widget. */
export type ChapterId = (typeof CHAPTERS)[number]['id'];

/** A chapter's title and text in a language. */
export function chapterText(chapter: Chapter, lang: Lang): ChapterText {
  return chapter[lang];
}
