import { defineStrings } from '../../ui/i18n';

export const STRINGS = defineStrings({
  en: {
    title: 'Frenet frame, curvature and torsion',
    summary: 'Scrub t along an editable 3D curve: the Frenet frame T, N, B, the osculating circle, and live κ and τ; it flips at an inflection and is undefined on a straight piece.',
    intro:
      'With only the tangent $\\hat{\\mathbf{T}} = \\mathbf{Q}\'/|\\mathbf{Q}\'|$ the orientation about the curve is open. The Frenet frame takes the other two directions from the second derivative: the binormal $\\hat{\\mathbf{B}} = \\mathbf{Q}\' \\times \\mathbf{Q}\'\' / |\\mathbf{Q}\' \\times \\mathbf{Q}\'\'|$ and the normal $\\hat{\\mathbf{N}} = \\hat{\\mathbf{B}} \\times \\hat{\\mathbf{T}}$, which points to the centre of the osculating circle of radius $1/\\kappa$. The torsion $\\tau$ measures how fast the frame turns about $\\hat{\\mathbf{T}}$ — how fast the curve leaves its osculating plane. Where $\\mathbf{Q}\' \\times \\mathbf{Q}\'\' = 0$ (a straight piece, an inflection) the frame does not exist, and across an inflection $\\hat{\\mathbf{N}}$ and $\\hat{\\mathbf{B}}$ flip.',
    state: 'A B-spline curve in space with {n} control points and the Frenet frame T̂, N̂, B̂ at t = {t}, at Q = {q}: curvature κ = {kappa}, torsion τ = {tau}.',
    stateClosed: 'A closed B-spline curve in space with {n} control points and the Frenet frame T̂, N̂, B̂ at t = {t}, at Q = {q}: curvature κ = {kappa}, torsion τ = {tau}.',
    description:
      'A 3D view of a B-spline with draggable control points, the point Q(t) with the unit tangent, normal and binormal arrows and the osculating circle; a plot of curvature and torsion over t; and the formulas for κ and τ with their current values.',
    viewTitle: 'The Frenet frame at $\\mathbf{Q}(t)$ — drag $P_i$; drag empty space to orbit',
    viewLabel: 'Frenet frame view: the curve, its control points, the frame T, N, B at Q(t) and the osculating circle',
    tLabel: 't, the curve parameter from 0 to 1',
    play: 't along the curve',
    circle: 'Osculating circle',
    plotTitle: 'Curvature $\\kappa(t)$ and torsion $\\tau(t)$',
    plotLabel: 'Curvature and torsion against t, with the cursor at the current t; a gap where the frame is undefined',
    kappaSeries: 'kappa',
    tauSeries: 'tau',
    formulaLabel: 'kappa equals the length of Q prime cross Q double prime over the length of Q prime cubed; tau equals Q prime cross Q double prime dot Q triple prime over the squared length of Q prime cross Q double prime',
    undefinedTex: '\\text{undefined: } \\mathbf{Q}\'\\times\\mathbf{Q}\'\' = 0',
    undefinedNote: 'At this t the Frenet frame is undefined: Q′ × Q″ = 0 (a straight piece or an inflection), so there is no normal and no binormal — only T̂.',
    flipNote: 'Across the inflection $\\hat{\\mathbf{N}}$ and $\\hat{\\mathbf{B}}$ flip: scrub t through it.',
    caption:
      'The curve is a uniform cubic B-spline ($C^2$: $\\kappa$ is continuous; $\\tau$ may jump at the joints, where $\\mathbf{Q}\'\'\'$ does). $\\hat{\\mathbf{T}}$ red, $\\hat{\\mathbf{N}}$ green, $\\hat{\\mathbf{B}}$ blue; the circle has radius $1/\\kappa$ and lies in the osculating plane of $\\hat{\\mathbf{T}}$ and $\\hat{\\mathbf{N}}$.',
    reset: 'Reset',
    resetLabel: 'Reset the widget to its starting curve and t',
    undefinedCell: 'undefined',
  },
  pl: {
    title: 'Ramka Freneta, krzywizna i skręcenie',
    summary: 'Przesuwaj t wzdłuż edytowalnej krzywej 3D: ramka Freneta T, N, B, okrąg ściśle styczny oraz bieżące κ i τ; odwraca się w punkcie przegięcia i nie istnieje na odcinku prostym.',
    intro:
      'Sama styczna $\\hat{\\mathbf{T}} = \\mathbf{Q}\'/|\\mathbf{Q}\'|$ nie ustala orientacji wokół krzywej. Ramka Freneta bierze pozostałe dwa kierunki z drugiej pochodnej: binormalną $\\hat{\\mathbf{B}} = \\mathbf{Q}\' \\times \\mathbf{Q}\'\' / |\\mathbf{Q}\' \\times \\mathbf{Q}\'\'|$ i normalną $\\hat{\\mathbf{N}} = \\hat{\\mathbf{B}} \\times \\hat{\\mathbf{T}}$, skierowaną do środka okręgu ściśle stycznego o promieniu $1/\\kappa$. Skręcenie $\\tau$ mierzy, jak szybko ramka obraca się wokół $\\hat{\\mathbf{T}}$ — jak szybko krzywa opuszcza płaszczyznę ściśle styczną. Tam, gdzie $\\mathbf{Q}\' \\times \\mathbf{Q}\'\' = 0$ (odcinek prosty, punkt przegięcia), ramka nie istnieje, a przy przejściu przez punkt przegięcia $\\hat{\\mathbf{N}}$ i $\\hat{\\mathbf{B}}$ się odwracają.',
    state: 'Krzywa B-sklejana w przestrzeni o {n} punktach kontrolnych z reperem Freneta T̂, N̂, B̂ dla t = {t}, w Q = {q}: krzywizna κ = {kappa}, skręcenie τ = {tau}.',
    stateClosed: 'Zamknięta krzywa B-sklejana w przestrzeni o {n} punktach kontrolnych z reperem Freneta T̂, N̂, B̂ dla t = {t}, w Q = {q}: krzywizna κ = {kappa}, skręcenie τ = {tau}.',
    description:
      'Widok 3D B-sklejanej krzywej z przeciąganymi punktami kontrolnymi, punkt Q(t) ze strzałkami jednostkowej stycznej, normalnej i binormalnej oraz okręgiem ściśle stycznym; wykres krzywizny i skręcenia względem t; wzory na κ i τ z bieżącymi wartościami.',
    viewTitle: 'Ramka Freneta w $\\mathbf{Q}(t)$ — przeciągaj $P_i$; przeciągnij puste miejsce, by obrócić',
    viewLabel: 'Widok ramki Freneta: krzywa, jej punkty kontrolne, ramka T, N, B w Q(t) i okrąg ściśle styczny',
    tLabel: 't, parametr krzywej od 0 do 1',
    play: 't wzdłuż krzywej',
    circle: 'Okrąg ściśle styczny',
    plotTitle: 'Krzywizna $\\kappa(t)$ i skręcenie $\\tau(t)$',
    plotLabel: 'Krzywizna i skręcenie względem t, z kursorem w bieżącym t; przerwa tam, gdzie ramka nie istnieje',
    kappaSeries: 'kappa',
    tauSeries: 'tau',
    formulaLabel: 'kappa równa się długość Q prim razy wektorowo Q bis przez długość Q prim do sześcianu; tau równa się Q prim razy wektorowo Q bis skalarnie Q tercja przez kwadrat długości Q prim razy wektorowo Q bis',
    undefinedTex: '\\text{nie istnieje: } \\mathbf{Q}\'\\times\\mathbf{Q}\'\' = 0',
    undefinedNote: 'W tym t ramka Freneta nie istnieje: Q′ × Q″ = 0 (odcinek prosty lub punkt przegięcia), więc nie ma normalnej ani binormalnej — tylko T̂.',
    flipNote: 'Przy przejściu przez punkt przegięcia $\\hat{\\mathbf{N}}$ i $\\hat{\\mathbf{B}}$ się odwracają: przesuń przez niego t.',
    caption:
      'Krzywa to jednorodna sześcienna B-sklejana ($C^2$: $\\kappa$ jest ciągła; $\\tau$ może skakać w węzłach, gdzie skacze $\\mathbf{Q}\'\'\'$). $\\hat{\\mathbf{T}}$ czerwona, $\\hat{\\mathbf{N}}$ zielona, $\\hat{\\mathbf{B}}$ niebieska; okrąg ma promień $1/\\kappa$ i leży w płaszczyźnie ściśle stycznej rozpiętej przez $\\hat{\\mathbf{T}}$ i $\\hat{\\mathbf{N}}$.',
    reset: 'Resetuj',
    resetLabel: 'Przywróć początkową krzywą i t',
    undefinedCell: 'brak',
  },
});
