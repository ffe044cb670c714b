import { defineStrings } from '../../ui/i18n';

/**
 * Placeholders (filled by `fill`, inside TeX too): {deg} the degree n, {level} a level r, {count} points of a
 * level, {prev} r − 1. No TeX group may be a bare word like {n} that is not meant as a placeholder.
 */
export const STRINGS = defineStrings({
  en: {
    title: 'Bezier curves and De Casteljau',
    summary: 'Drag P0…Pn (degree 1–10); step through De Casteljau’s linear interpolations, scrub t, see the Bernstein weights and Q(t) = [t³ t² t 1]·M_B·G.',
    intro:
      'A Bezier curve is a variation of the Hermite curve: the tangent vectors are specified indirectly, by intermediate control points. De Casteljau’s construction finds $\\mathbf{Q}(t)$ by repeated linear interpolation: every level interpolates between neighbouring points of the level above with the same $t$, $P_{i,r} = (1 - t)P_{i,r-1} + t\\,P_{i+1,r-1}$, until one point is left. The same curve in the Bernstein form is $\\mathbf{Q}(t) = \\sum_i B_{i,n}(t) P_i$, and for the cubic in matrix form $\\mathbf{Q} = [t^3\\ t^2\\ t\\ 1] \\cdot M_B \\cdot [\\mathbf{p}_0\\ \\mathbf{p}_1\\ \\mathbf{p}_2\\ \\mathbf{p}_3]^T$.',
    state: 'Bezier curve of degree {n} with the control points {points}; Q({t}) = {q}.',
    description:
      'A Bezier curve with its draggable control points P0 to Pn, the levels of De Casteljau’s construction at the current t drawn in their own colours down to the point Q(t) on the curve, the Bernstein polynomials with a cursor at t, and the matrix or Bernstein form with the current numbers. Toggles show the end tangents as Hermite vectors, the two control polygons of the curve split at t, and the convex hull of the control points.',
    viewTitle: 'De Casteljau’s construction of $\\mathbf{Q}(t)$ — drag the points; double-click adds one',
    viewLabel: 'Bezier curve view: drag the control points P0 to Pn',
    point: 'P{i}',
    q: 'Q(t)',
    basisTitle: 'Bernstein polynomials $B_{i,n}(t) = \\binom{n}{i} t^i (1-t)^{n-i}$: the weight of $P_i$ at $t$',
    basisLabel: 'The Bernstein polynomials of degree {deg} as functions of t, with the cursor at the current t',
    formulaLabel: 'Q of t with the current numbers',
    tLabel: 't, the curve parameter from 0 to 1',
    play: 't along the curve',
    stepsLabel: 'De Casteljau level',
    step0: 'Level 0: the control polygon $P_{0,0} \\dots P_{{deg},0}$ — the {count} control points (degree $n = {deg}$).',
    stepLevel: 'Level {level}: $P_{i,{level}} = (1 - t)\\,P_{i,{prev}} + t\\,P_{i+1,{prev}}$ — {count} points, each the fraction $t$ along a segment of level {prev}.',
    stepLast: 'Level {deg}: one point is left, $P_{0,{deg}}(t) = \\mathbf{Q}(t)$ — the point of the curve at $t$.',
    hull: 'Convex hull',
    split: 'Split at $t$',
    hermite: 'As Hermite $\\mathbf{v}_0, \\mathbf{v}_1$',
    reset: 'Reset',
    resetLabel: 'Reset the curve to its starting configuration',
    caption:
      'The curve starts at $P_0$ heading towards $P_1$, ends at $P_n$ coming from $P_{n-1}$, and stays inside the convex hull of its control points (every $B_{i,n}(t) \\ge 0$ and they sum to 1).',
    alphaNote:
      'As Hermite: the slide’s $\\alpha$ is 3 for the cubic, the degree: differentiating the Bernstein form gives $\\mathbf{Q}\'(0) = n(P_1 - P_0)$ and $\\mathbf{Q}\'(1) = n(P_n - P_{n-1})$. The arrows are drawn at $\\tfrac13$: $P_1 = P_0 + \\tfrac13\\mathbf{v}_0$, $P_2 = P_3 - \\tfrac13\\mathbf{v}_1$.',
    alphaNoteOther: ' At degree {deg} the factor is {deg} (arrows at $\\tfrac{1}{{deg}}$); only the cubic is also a Hermite curve.',
    splitNote: 'Split at $t$: the first points of the levels are the control polygon of the curve on $[0, t]$, the last points that of $[t, 1]$.',
    stepClamped: '“step={step}” is more than the degree {deg}; showing the whole construction.',
  },
  pl: {
    title: 'Krzywe Béziera i algorytm de Casteljau',
    summary: 'Przeciągaj P0…Pn (stopień 1–10); przechodź krok po kroku przez interpolacje liniowe de Casteljau, zmieniaj t, obserwuj wagi Bernsteina i Q(t) = [t³ t² t 1]·M_B·G.',
    intro:
      'Krzywa Béziera to odmiana krzywej Hermite’a: wektory styczne są zadane pośrednio, przez pośrednie punkty kontrolne. Konstrukcja de Casteljau wyznacza $\\mathbf{Q}(t)$ przez powtarzaną interpolację liniową: każdy poziom interpoluje między sąsiednimi punktami poziomu wyżej z tym samym $t$, $P_{i,r} = (1 - t)P_{i,r-1} + t\\,P_{i+1,r-1}$, aż zostanie jeden punkt. Ta sama krzywa w postaci Bernsteina to $\\mathbf{Q}(t) = \\sum_i B_{i,n}(t) P_i$, a dla krzywej sześciennej w postaci macierzowej $\\mathbf{Q} = [t^3\\ t^2\\ t\\ 1] \\cdot M_B \\cdot [\\mathbf{p}_0\\ \\mathbf{p}_1\\ \\mathbf{p}_2\\ \\mathbf{p}_3]^T$.',
    state: 'Krzywa Béziera stopnia {n} o punktach kontrolnych {points}; Q({t}) = {q}.',
    description:
      'Krzywa Béziera z przeciąganymi punktami kontrolnymi P0 do Pn, poziomy konstrukcji de Casteljau dla bieżącego t, każdy w swoim kolorze, aż do punktu Q(t) na krzywej, wielomiany Bernsteina z kursorem w t oraz postać macierzowa lub Bernsteina z bieżącymi liczbami. Przełączniki pokazują styczne na końcach jako wektory Hermite’a, dwa wielokąty kontrolne krzywej podzielonej w t i otoczkę wypukłą punktów kontrolnych.',
    viewTitle: 'Konstrukcja de Casteljau punktu $\\mathbf{Q}(t)$ — przeciągaj punkty; dwuklik dodaje punkt',
    viewLabel: 'Widok krzywej Béziera: przeciągaj punkty kontrolne P0 do Pn',
    point: 'P{i}',
    q: 'Q(t)',
    basisTitle: 'Wielomiany Bernsteina $B_{i,n}(t) = \\binom{n}{i} t^i (1-t)^{n-i}$: waga $P_i$ w $t$',
    basisLabel: 'Wielomiany Bernsteina stopnia {deg} w zależności od t, z kursorem w bieżącym t',
    formulaLabel: 'Q od t z bieżącymi liczbami',
    tLabel: 't, parametr krzywej od 0 do 1',
    play: 't wzdłuż krzywej',
    stepsLabel: 'Poziom de Casteljau',
    step0: 'Poziom 0: wielokąt kontrolny $P_{0,0} \\dots P_{{deg},0}$ — punkty kontrolne: {count} (stopień $n = {deg}$).',
    stepLevel: 'Poziom {level}: $P_{i,{level}} = (1 - t)\\,P_{i,{prev}} + t\\,P_{i+1,{prev}}$ — punkty: {count}, każdy w ułamku $t$ odcinka poziomu {prev}.',
    stepLast: 'Poziom {deg}: został jeden punkt, $P_{0,{deg}}(t) = \\mathbf{Q}(t)$ — punkt krzywej dla $t$.',
    hull: 'Otoczka wypukła',
    split: 'Podział w $t$',
    hermite: 'Jako Hermite $\\mathbf{v}_0, \\mathbf{v}_1$',
    reset: 'Resetuj',
    resetLabel: 'Przywróć początkowy kształt krzywej',
    caption:
      'Krzywa zaczyna się w $P_0$ w kierunku $P_1$, kończy w $P_n$ nadchodząc od $P_{n-1}$ i nie wychodzi poza otoczkę wypukłą punktów kontrolnych (każde $B_{i,n}(t) \\ge 0$, a ich suma to 1).',
    alphaNote:
      'Jako Hermite: $\\alpha$ ze slajdu to dla krzywej sześciennej 3, czyli stopień: pochodna postaci Bernsteina daje $\\mathbf{Q}\'(0) = n(P_1 - P_0)$ i $\\mathbf{Q}\'(1) = n(P_n - P_{n-1})$. Strzałki mają $\\tfrac13$ długości: $P_1 = P_0 + \\tfrac13\\mathbf{v}_0$, $P_2 = P_3 - \\tfrac13\\mathbf{v}_1$.',
    alphaNoteOther: ' Dla stopnia {deg} współczynnik wynosi {deg} (strzałki w $\\tfrac{1}{{deg}}$); tylko krzywa sześcienna jest też krzywą Hermite’a.',
    splitNote: 'Podział w $t$: pierwsze punkty poziomów tworzą wielokąt kontrolny krzywej na $[0, t]$, ostatnie — krzywej na $[t, 1]$.',
    stepClamped: '„step={step}” przekracza stopień {deg}; pokazuję całą konstrukcję.',
  },
});
