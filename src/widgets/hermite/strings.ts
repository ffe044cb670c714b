import { defineStrings } from '../../ui/i18n';

export const STRINGS = defineStrings({
  en: {
    title: 'Hermite curves',
    summary: 'Drag p0, p1 and the tangents v0, v1; scrub t and watch Q(t) = [t³ t² t 1]·M_H·G.',
    intro:
      'A Hermite curve is a cubic determined by its endpoints $\\mathbf{p}_0$, $\\mathbf{p}_1$ and the tangent vectors (velocities) $\\mathbf{v}_0$, $\\mathbf{v}_1$ at the endpoints: $\\mathbf{Q}(0) = \\mathbf{p}_0$, $\\mathbf{Q}(1) = \\mathbf{p}_1$, $\\mathbf{Q}\'(0) = \\mathbf{v}_0$, $\\mathbf{Q}\'(1) = \\mathbf{v}_1$. Solving for $\\mathbf{a}, \\mathbf{b}, \\mathbf{c}, \\mathbf{d}$ gives $\\mathbf{Q} = [t^3\\ t^2\\ t\\ 1] \\cdot M_H \\cdot [\\mathbf{p}_0\\ \\mathbf{p}_1\\ \\mathbf{v}_0\\ \\mathbf{v}_1]^T$.',
    state: 'Hermite curve from p0 {p0} to p1 {p1}, velocities v0 = {v0} and v1 = {v1}; Q({t}) = {q}.',
    description:
      'A cubic Hermite curve from p0 to p1 with its tangent arrows v0 and v1 drawn at a third of their length, the point Q(t) with its velocity, the four blending functions of t, and the matrix form with the current numbers.',
    viewTitle: 'Curve $\\mathbf{Q}(t)$ — drag the points; drag empty space to pan',
    viewLabel: 'Hermite curve view: drag p0, p1 and the tips of v0 and v1',
    p0: 'p0',
    p1: 'p1',
    v0Tip: 'v0 tip',
    v1Tip: 'v1 tip',
    q: 'Q(t), point on the curve: drag along the curve to change t',
    basisTitle: 'Blending functions: the columns of $[t^3\\ t^2\\ t\\ 1] \\cdot M_H$',
    basisLabel: 'Hermite blending functions of t, with the cursor at the current t',
    formulaLabel: 'Q of t equals the row t cubed, t squared, t, 1, times the Hermite matrix M H, times the geometry matrix p0, p1, v0, v1',
    tLabel: 't, the curve parameter from 0 to 1',
    play: 't along the curve',
    bezier: 'Bezier points $P_1, P_2$',
    reset: 'Reset',
    resetLabel: 'Reset the curve to its starting configuration',
    caption:
      'Arrows are drawn at a third of the velocity: the tip of $\\tfrac13\\mathbf{v}_0$ is the Bezier point $P_1 = \\mathbf{p}_0 + \\tfrac13\\mathbf{v}_0$, and the hollow point is $P_2 = \\mathbf{p}_1 - \\tfrac13\\mathbf{v}_1$.',
    v0Zero: '$\\mathbf{v}_0 = 0$: the curve leaves $\\mathbf{p}_0$ at rest. ',
    v1Zero: '$\\mathbf{v}_1 = 0$: the curve arrives at $\\mathbf{p}_1$ at rest.',
  },
  pl: {
    title: 'Krzywe Hermite’a',
    summary: 'Przeciągaj p0, p1 i styczne v0, v1; zmieniaj t i obserwuj Q(t) = [t³ t² t 1]·M_H·G.',
    intro:
      'Krzywa Hermite’a to krzywa sześcienna wyznaczona przez punkty końcowe $\\mathbf{p}_0$, $\\mathbf{p}_1$ i wektory styczne (prędkości) $\\mathbf{v}_0$, $\\mathbf{v}_1$ w tych punktach: $\\mathbf{Q}(0) = \\mathbf{p}_0$, $\\mathbf{Q}(1) = \\mathbf{p}_1$, $\\mathbf{Q}\'(0) = \\mathbf{v}_0$, $\\mathbf{Q}\'(1) = \\mathbf{v}_1$. Rozwiązanie względem $\\mathbf{a}, \\mathbf{b}, \\mathbf{c}, \\mathbf{d}$ daje $\\mathbf{Q} = [t^3\\ t^2\\ t\\ 1] \\cdot M_H \\cdot [\\mathbf{p}_0\\ \\mathbf{p}_1\\ \\mathbf{v}_0\\ \\mathbf{v}_1]^T$.',
    state: 'Krzywa Hermite’a od p0 {p0} do p1 {p1}, prędkości v0 = {v0} i v1 = {v1}; Q({t}) = {q}.',
    description:
      'Krzywa sześcienna Hermite’a od p0 do p1 ze strzałkami stycznych v0 i v1 w jednej trzeciej długości, punkt Q(t) z prędkością, cztery funkcje mieszające t oraz postać macierzowa z bieżącymi liczbami.',
    viewTitle: 'Krzywa $\\mathbf{Q}(t)$ — przeciągaj punkty; przeciągnij puste miejsce, by przesunąć widok',
    viewLabel: 'Widok krzywej Hermite’a: przeciągaj p0, p1 oraz końce v0 i v1',
    p0: 'p0',
    p1: 'p1',
    v0Tip: 'koniec v0',
    v1Tip: 'koniec v1',
    q: 'Q(t), punkt na krzywej: przeciągnij wzdłuż krzywej, by zmienić t',
    basisTitle: 'Funkcje mieszające: kolumny $[t^3\\ t^2\\ t\\ 1] \\cdot M_H$',
    basisLabel: 'Funkcje mieszające Hermite’a w zależności od t, z kursorem w bieżącym t',
    formulaLabel: 'Q od t równa się wiersz t do sześcianu, t do kwadratu, t, 1, razy macierz Hermite’a M H, razy macierz geometrii p0, p1, v0, v1',
    tLabel: 't, parametr krzywej od 0 do 1',
    play: 't wzdłuż krzywej',
    bezier: 'Punkty Béziera $P_1, P_2$',
    reset: 'Resetuj',
    resetLabel: 'Przywróć początkowy kształt krzywej',
    caption:
      'Strzałki mają jedną trzecią długości prędkości: koniec $\\tfrac13\\mathbf{v}_0$ to punkt Béziera $P_1 = \\mathbf{p}_0 + \\tfrac13\\mathbf{v}_0$, a pusty punkt to $P_2 = \\mathbf{p}_1 - \\tfrac13\\mathbf{v}_1$.',
    v0Zero: '$\\mathbf{v}_0 = 0$: krzywa rusza z $\\mathbf{p}_0$ ze spoczynku. ',
    v1Zero: '$\\mathbf{v}_1 = 0$: krzywa dochodzi do $\\mathbf{p}_1$ ze spoczynkiem.',
  },
});
