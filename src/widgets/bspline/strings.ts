import { defineStrings } from '../../ui/i18n';

/** Placeholders (filled by `fill`): {i} the point's index, {k} segments moved, {segs} all segments, {range} where, {tRange} where the Bezier moves. */
export const STRINGS = defineStrings({
  en: {
    title: 'Bezier of degree 10 versus B-spline',
    summary: 'The same 11 points drive a degree-10 Bezier curve and a uniform cubic B-spline: drag one and see global against local control.',
    intro:
      'A single Bezier curve through many control points has a high degree, and every point pulls on all of it: with 11 points the curve has degree 10 and each Bernstein polynomial $B_{i,10}(t)$ is non-zero on the whole of $0 < t < 1$. A uniform cubic B-spline on the same points is built from 8 cubic segments; segment $s$ uses only $P_s \\dots P_{s+3}$, so each basis function $N_i(u)$ lives on at most four segments and moving a point changes only the curve near it (local control). The B-spline is $C^2$ and approximates its points rather than passing through them.',
    state: 'Open uniform cubic B-spline with {n} control points {points}; P{sel} selected.',
    stateClosed: 'Closed uniform cubic B-spline with {n} control points {points}; P{sel} selected.',
    description:
      'Eleven draggable control points with the degree-10 Bezier curve they define and the uniform cubic B-spline of 8 segments on the same points, in two colours. The part of each curve that the selected or dragged point moves is highlighted, and the curves before the drag stay as faint ghosts while dragging. Two plots show the 11 Bernstein polynomials of degree 10 and the 11 cubic B-spline basis functions with their supports, the selected point’s function emphasised.',
    viewTitle: 'The same 11 points — drag one: what moves?',
    viewLabel: 'Curve view: drag the control points P0 to P10',
    point: 'P{i}',
    bezierKey: 'Bezier, degree 10',
    bsplineKey: 'Uniform cubic B-spline',
    closed: 'Closed loop (B-spline)',
    reset: 'Reset',
    resetLabel: 'Reset the points to their starting configuration',
    bernsteinTitle: 'Bezier: $B_{i,10}(t)$, each non-zero on all of $0 < t < 1$',
    bernsteinLabel: 'The 11 Bernstein polynomials of degree 10 as functions of t; the selected point’s is emphasised',
    basisTitle: 'B-spline: $N_i(u)$, non-zero on ≤ 4 segments (dashed: support)',
    basisLabel: 'The 11 cubic B-spline basis functions as functions of u; the selected point’s is emphasised and its support marked',
    caption:
      'Bezier curves of high degree have global control: moving one control point moves the whole curve. The B-spline has local control: a point influences only the four segments that use it.',
    live: '$P_{{i}}$: the Bezier curve moves everywhere ($B_{{i},10}(t) > 0$ for all $0 < t < 1$); the B-spline moves on {k} of its {segs} segments, $u \\in {range}$.',
    liveEnd: '$P_{{i}}$: the Bezier curve moves everywhere but at its other end ($B_{{i},10}(t) > 0$ for ${tRange}$); the B-spline moves on {k} of its {segs} segments, $u \\in {range}$.',
  },
  pl: {
    title: 'Bézier stopnia 10 a B-splajn',
    summary: 'Te same 11 punktów wyznacza krzywą Béziera stopnia 10 i jednorodny sześcienny B-splajn: przeciągnij punkt i porównaj sterowanie globalne z lokalnym.',
    intro:
      'Pojedyncza krzywa Béziera o wielu punktach kontrolnych ma wysoki stopień i każdy punkt wpływa na całą krzywą: przy 11 punktach stopień wynosi 10, a każdy wielomian Bernsteina $B_{i,10}(t)$ jest niezerowy na całym przedziale $0 < t < 1$. Jednorodny sześcienny B-splajn na tych samych punktach składa się z 8 segmentów; segment $s$ używa tylko $P_s \\dots P_{s+3}$, więc każda funkcja bazowa $N_i(u)$ jest niezerowa na co najwyżej czterech segmentach, a przesunięcie punktu zmienia krzywą tylko w jego pobliżu (sterowanie lokalne). B-splajn jest klasy $C^2$ i przybliża punkty, zamiast przez nie przechodzić.',
    state: 'Otwarty jednorodny sześcienny B-splajn o {n} punktach kontrolnych {points}; wybrany P{sel}.',
    stateClosed: 'Zamknięty jednorodny sześcienny B-splajn o {n} punktach kontrolnych {points}; wybrany P{sel}.',
    description:
      'Jedenaście przeciąganych punktów kontrolnych, wyznaczona przez nie krzywa Béziera stopnia 10 i jednorodny sześcienny B-splajn z 8 segmentów na tych samych punktach, w dwóch kolorach. Część każdej krzywej poruszana przez wybrany lub przeciągany punkt jest wyróżniona, a podczas przeciągania krzywe sprzed ruchu zostają jako blade cienie. Dwa wykresy pokazują 11 wielomianów Bernsteina stopnia 10 i 11 sześciennych funkcji bazowych B-splajnu z ich nośnikami, z wyróżnioną funkcją wybranego punktu.',
    viewTitle: 'Te same 11 punktów — przeciągnij jeden: co się rusza?',
    viewLabel: 'Widok krzywych: przeciągaj punkty kontrolne P0 do P10',
    point: 'P{i}',
    bezierKey: 'Bézier, stopień 10',
    bsplineKey: 'Jednorodny sześcienny B-splajn',
    closed: 'Pętla zamknięta (B-splajn)',
    reset: 'Resetuj',
    resetLabel: 'Przywróć początkowe położenie punktów',
    bernsteinTitle: 'Bézier: $B_{i,10}(t)$, każdy niezerowy na całym $0 < t < 1$',
    bernsteinLabel: '11 wielomianów Bernsteina stopnia 10 w zależności od t; wielomian wybranego punktu jest wyróżniony',
    basisTitle: 'B-splajn: $N_i(u)$, niezerowa na ≤ 4 segmentach (przerywane: nośnik)',
    basisLabel: '11 sześciennych funkcji bazowych B-splajnu w zależności od u; funkcja wybranego punktu jest wyróżniona, a jej nośnik zaznaczony',
    caption:
      'Krzywe Béziera wysokiego stopnia mają sterowanie globalne: przesunięcie jednego punktu kontrolnego porusza całą krzywą. B-splajn ma sterowanie lokalne: punkt wpływa tylko na cztery segmenty, które go używają.',
    live: '$P_{{i}}$: krzywa Béziera rusza się wszędzie ($B_{{i},10}(t) > 0$ dla wszystkich $0 < t < 1$); B-splajn rusza się na {k} z {segs} segmentów, $u \\in {range}$.',
    liveEnd: '$P_{{i}}$: krzywa Béziera rusza się wszędzie poza drugim końcem ($B_{{i},10}(t) > 0$ dla ${tRange}$); B-splajn rusza się na {k} z {segs} segmentów, $u \\in {range}$.',
  },
});
