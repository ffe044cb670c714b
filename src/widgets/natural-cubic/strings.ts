import { defineStrings } from '../../ui/i18n';

export const STRINGS = defineStrings({
  en: {
    title: 'Natural cubic curves and the natural cubic spline',
    summary: 'Four points at t1 < t2 < t3 < t4 determine a cubic through them (T⁻¹ live, its condition number); then a C² spline through N points with zero second derivatives at the ends.',
    intro:
      'Four constraints determine a cubic: asking $\\mathbf{Q}(t_i)$ to pass through four points gives the linear system $[\\mathbf{Q}(t_1); \\dots; \\mathbf{Q}(t_4)] = T \\cdot [\\mathbf{a}; \\mathbf{b}; \\mathbf{c}; \\mathbf{d}]$, whose rows are the powers $[t_i^3\\ t_i^2\\ t_i\\ 1]$, so $\\mathbf{Q}(t) = [t^3\\ t^2\\ t\\ 1] \\cdot T^{-1} \\cdot [\\mathbf{Q}(t_1); \\dots; \\mathbf{Q}(t_4)]$. Drag the points and the four $t_i$ on the $t$ axis: when two $t_i$ nearly coincide, $T$ is ill-conditioned. A spline is a curve that is piecewise-defined and smooth where the pieces connect: the natural cubic spline through $N$ points is $C^2$ at every joint, with $\\mathbf{Q}\'\' = \\mathbf{0}$ at both ends.',
    state: 'A cubic through four points: {through}. A natural cubic spline through {n} points {points}.',
    description:
      'Left: a cubic curve through four draggable points Q(t1) to Q(t4), and below it a t axis with the four draggable parameter values t1 to t4. The formula shows the matrix T of the powers of the ti, its inverse and its condition number. Right: a natural cubic spline through a list of points, with the second derivative drawn as an arrow at every point; it is zero at both ends.',
    viewTitle: 'Cubic through four points $\\mathbf{Q}(t_1), \\dots, \\mathbf{Q}(t_4)$ — drag the points',
    viewLabel: 'Natural cubic curve view: drag the four points Q(t1) to Q(t4)',
    axisTitle: 'Parameter values $t_1 < t_2 < t_3 < t_4$ — drag them along $t$',
    axisLabel: 't axis: drag t1, t2, t3 and t4; they keep their order',
    splineTitle: 'Natural cubic spline through $N$ points — double-click to add, Delete removes',
    splineLabel: 'Natural cubic spline view: drag the points, add and remove them',
    point: 'Q(t{i})',
    tHandle: 't{i} = {t}',
    splinePoint: 'P{i}',
    formulaLabel: 'Q of t equals the row t cubed, t squared, t, 1, times T inverse, times the four points; T, its inverse and the condition number of T with the current numbers',
    splineFormulaLabel: 'The second derivative of the spline at its first and its last point, both zero',
    even: 'Even $t_i$',
    evenLabel: 'Put t1 to t4 at 0, 1/3, 2/3 and 1',
    crowd: '$t_2 \\approx t_3$',
    crowdLabel: 'Put t2 and t3 next to each other: T becomes ill-conditioned',
    reset: 'Reset',
    resetLabel: 'Reset both curves to their starting configuration',
    caption:
      'Every $t_i$ is a row $[t_i^3\\ t_i^2\\ t_i\\ 1]$ of $T$. Two nearly equal $t_i$ make two nearly equal rows: $T$ is close to singular and the condition number $\\kappa = \\|T\\|_\\infty \\|T^{-1}\\|_\\infty$ grows — about $\\log_{10} \\kappa$ digits of the data are lost in $T^{-1}$. The spline arrows are $\\mathbf{Q}\'\'$ at the points, at a tenth of their length.',
    illConditioned:
      '$\\kappa = {kappa} > 10^4$: $T$ is ill-conditioned ($t_{{i}}$ and $t_{{j}}$ are only {gap} apart), so the three decimals of the $t_i$ no longer determine the curve. The cubic is not drawn; the faded curve is the last well-conditioned one.',
    badTs: 'The parameter values must increase by at least {gap}: t1 < t2 < t3 < t4 (got {ts}); the default values are used.',
    joints: 'Joints $P_1 \\dots P_{{last}}$: {classes}, measured by the core’s continuity().',
    allC2: '$C^2$ at all {n}',
    ends: 'At the ends $\\mathbf{Q}\'\'$ is held at zero; the largest $|\\mathbf{Q}\'\'|$ inside is {max}.',
  },
  pl: {
    title: 'Naturalne krzywe sześcienne i naturalny splajn sześcienny',
    summary: 'Cztery punkty w t1 < t2 < t3 < t4 wyznaczają krzywą sześcienną (T⁻¹ na żywo, wskaźnik uwarunkowania); potem splajn C² przez N punktów z zerowymi drugimi pochodnymi na końcach.',
    intro:
      'Cztery warunki wyznaczają krzywą sześcienną: żądanie, by $\\mathbf{Q}(t_i)$ przechodziła przez cztery punkty, daje układ liniowy $[\\mathbf{Q}(t_1); \\dots; \\mathbf{Q}(t_4)] = T \\cdot [\\mathbf{a}; \\mathbf{b}; \\mathbf{c}; \\mathbf{d}]$, którego wiersze to potęgi $[t_i^3\\ t_i^2\\ t_i\\ 1]$, więc $\\mathbf{Q}(t) = [t^3\\ t^2\\ t\\ 1] \\cdot T^{-1} \\cdot [\\mathbf{Q}(t_1); \\dots; \\mathbf{Q}(t_4)]$. Przeciągaj punkty i cztery wartości $t_i$ na osi $t$: gdy dwie $t_i$ prawie się pokrywają, macierz $T$ jest źle uwarunkowana. Splajn to krzywa określona kawałkami, gładka w miejscach połączeń: naturalny splajn sześcienny przez $N$ punktów jest klasy $C^2$ w każdym połączeniu, a na obu końcach $\\mathbf{Q}\'\' = \\mathbf{0}$.',
    state: 'Krzywa sześcienna przez cztery punkty: {through}. Naturalny splajn sześcienny przez {n} punktów {points}.',
    description:
      'Po lewej: krzywa sześcienna przez cztery przeciągane punkty od Q(t1) do Q(t4), pod nią oś t z czterema przeciąganymi wartościami parametru od t1 do t4. Wzór pokazuje macierz T potęg ti, jej odwrotność i wskaźnik uwarunkowania. Po prawej: naturalny splajn sześcienny przez listę punktów, z drugą pochodną narysowaną strzałką w każdym punkcie; na obu końcach jest zerowa.',
    viewTitle: 'Krzywa sześcienna przez cztery punkty $\\mathbf{Q}(t_1), \\dots, \\mathbf{Q}(t_4)$ — przeciągaj punkty',
    viewLabel: 'Widok naturalnej krzywej sześciennej: przeciągaj cztery punkty od Q(t1) do Q(t4)',
    axisTitle: 'Wartości parametru $t_1 < t_2 < t_3 < t_4$ — przeciągaj je wzdłuż $t$',
    axisLabel: 'Oś t: przeciągaj t1, t2, t3 i t4; zachowują kolejność',
    splineTitle: 'Naturalny splajn sześcienny przez $N$ punktów — dwuklik dodaje, Delete usuwa',
    splineLabel: 'Widok naturalnego splajnu sześciennego: przeciągaj punkty, dodawaj je i usuwaj',
    point: 'Q(t{i})',
    tHandle: 't{i} = {t}',
    splinePoint: 'P{i}',
    formulaLabel: 'Q od t równa się wiersz t do sześcianu, t do kwadratu, t, 1, razy odwrotność T, razy cztery punkty; T, jej odwrotność i wskaźnik uwarunkowania T z bieżącymi liczbami',
    splineFormulaLabel: 'Druga pochodna splajnu w pierwszym i ostatnim punkcie, obie zerowe',
    even: 'Równe odstępy $t_i$',
    evenLabel: 'Ustaw t1 do t4 w 0, 1/3, 2/3 i 1',
    crowd: '$t_2 \\approx t_3$',
    crowdLabel: 'Ustaw t2 i t3 tuż obok siebie: T staje się źle uwarunkowana',
    reset: 'Resetuj',
    resetLabel: 'Przywróć początkowy kształt obu krzywych',
    caption:
      'Każda $t_i$ to wiersz $[t_i^3\\ t_i^2\\ t_i\\ 1]$ macierzy $T$. Dwie prawie równe $t_i$ dają dwa prawie równe wiersze: $T$ jest bliska osobliwej, a wskaźnik uwarunkowania $\\kappa = \\|T\\|_\\infty \\|T^{-1}\\|_\\infty$ rośnie — w $T^{-1}$ ginie około $\\log_{10} \\kappa$ cyfr danych. Strzałki splajnu to $\\mathbf{Q}\'\'$ w punktach, w jednej dziesiątej długości.',
    illConditioned:
      '$\\kappa = {kappa} > 10^4$: macierz $T$ jest źle uwarunkowana ($t_{{i}}$ i $t_{{j}}$ dzieli tylko {gap}), więc trzy miejsca po przecinku wartości $t_i$ nie wyznaczają już krzywej. Krzywa nie jest rysowana; blada krzywa to ostatnia dobrze uwarunkowana.',
    badTs: 'Wartości parametru muszą rosnąć co najmniej o {gap}: t1 < t2 < t3 < t4 (podano {ts}); użyto wartości domyślnych.',
    joints: 'Połączenia $P_1 \\dots P_{{last}}$: {classes}, zmierzone funkcją continuity() z rdzenia.',
    allC2: '$C^2$ we wszystkich {n}',
    ends: 'Na końcach $\\mathbf{Q}\'\'$ jest równa zeru; największa $|\\mathbf{Q}\'\'|$ wewnątrz to {max}.',
  },
});
