import { defineStrings } from '../../ui/i18n';

export const STRINGS = defineStrings({
  en: {
    title: 'Linear interpolation between keyframes',
    summary: 'Drag the key points; the inbetweens by Q(t) = (1 − t)p0 + t·p1, one dot per frame; play the motion and watch the speed jump at every key (Catmull-Rom for contrast).',
    intro:
      'Given a set of points, what are the most reasonable points in between? Linear interpolation joins consecutive keys by $Q(t) = (1 - t)\\,p_0 + t\\,p_1$, $0 \\le t \\le 1$: every frame between two keys is a point on the straight segment. The motion turns a corner at every key and its velocity $p_1 - p_0$ jumps there — a non-linear motion may need a large number of keyframes.',
    state: 'Linear interpolation between {n} keys one second apart: {keys}; at {time} s the object is at {q}.',
    description:
      'Six key points of a motion joined by straight segments, with one dot per frame of the linearly interpolated inbetweens and an object moving along them; below, the speed over time, a step function that jumps at every key. Optionally the smooth Catmull-Rom motion through the same keys and its speed.',
    viewTitle: 'Keys $p_i$ and the inbetweens, one dot per frame — drag the keys; double-click adds one',
    viewLabel: 'Keyframe view: drag the key points; the frames of the linear interpolation are dots',
    key: 'p{i}, key at {i} s',
    plotTitle: 'Speed $|Q\'|$ over time — the keys are the vertical lines',
    plotLabel: 'Speed of the motion over time: linear interpolation (a step function) and, when shown, Catmull-Rom',
    speedLinear: 'linear, speed',
    speedSmooth: 'Catmull-Rom, speed',
    timeLabel: 'time in seconds (keys are 1 s apart)',
    play: 'the motion',
    fpsTex: '\\text{frames/s}',
    fpsLabel: 'frames per second: how many inbetweens each key interval gets',
    smooth: 'Catmull-Rom through the same keys',
    reset: 'Reset',
    resetLabel: 'Reset the keys, the frame rate and the time',
    formulaLabel: 'Q of t equals 1 minus t times p i plus t times p i plus 1; its velocity is p i plus 1 minus p i',
    caption:
      'Linear interpolation: limitations — between two keys the object moves on a straight line at constant speed; at every key the direction turns a corner and the speed jumps (the steps in the plot). A non-linear motion may need a large number of keyframes. Catmull-Rom through the same keys passes every key with a continuous velocity.',
    frames: '{keys} keys, {seconds} s at {fps} frames/s = {frames} frames: {inbetweens} of them inbetweens.',
    frameSingular: '{keys} keys, {seconds} s at 1 frame/s = {frames} frames: the keys only, no inbetweens.',
  },
  pl: {
    title: 'Interpolacja liniowa między klatkami kluczowymi',
    summary: 'Przeciągaj punkty kluczowe; klatki pośrednie z Q(t) = (1 − t)p0 + t·p1, jedna kropka na klatkę; odtwórz ruch i zobacz skok prędkości w każdym kluczu (dla porównania Catmull-Rom).',
    intro:
      'Mając zbiór punktów, jakie punkty pośrednie są najrozsądniejsze? Interpolacja liniowa łączy kolejne klucze wzorem $Q(t) = (1 - t)\\,p_0 + t\\,p_1$, $0 \\le t \\le 1$: każda klatka między dwoma kluczami jest punktem na odcinku prostej. W każdym kluczu ruch skręca pod kątem, a prędkość $p_1 - p_0$ zmienia się skokowo — ruch nieliniowy może wymagać bardzo wielu klatek kluczowych.',
    state: 'Interpolacja liniowa między {n} kluczami co sekundę: {keys}; w chwili {time} s obiekt jest w {q}.',
    description:
      'Sześć punktów kluczowych ruchu połączonych odcinkami, z kropką dla każdej klatki pośredniej interpolacji liniowej i obiektem poruszającym się po nich; poniżej prędkość w czasie, funkcja schodkowa ze skokiem w każdym kluczu. Opcjonalnie gładki ruch Catmulla-Roma przez te same klucze i jego prędkość.',
    viewTitle: 'Klucze $p_i$ i klatki pośrednie, jedna kropka na klatkę — przeciągaj klucze; dwuklik dodaje nowy',
    viewLabel: 'Widok klatek kluczowych: przeciągaj punkty kluczowe; klatki interpolacji liniowej to kropki',
    key: 'p{i}, klucz w {i} s',
    plotTitle: 'Prędkość $|Q\'|$ w czasie — klucze to pionowe linie',
    plotLabel: 'Prędkość ruchu w czasie: interpolacja liniowa (funkcja schodkowa) oraz, gdy włączony, Catmull-Rom',
    speedLinear: 'liniowa, prędkość',
    speedSmooth: 'Catmull-Rom, prędkość',
    timeLabel: 'czas w sekundach (klucze co 1 s)',
    play: 'ruch',
    fpsTex: '\\text{klatek/s}',
    fpsLabel: 'klatek na sekundę: ile klatek pośrednich dostaje każdy odstęp między kluczami',
    smooth: 'Catmull-Rom przez te same klucze',
    reset: 'Resetuj',
    resetLabel: 'Przywróć klucze, liczbę klatek i czas',
    formulaLabel: 'Q od t równa się 1 minus t razy p i plus t razy p i plus 1; prędkość to p i plus 1 minus p i',
    caption:
      'Interpolacja liniowa: ograniczenia — między dwoma kluczami obiekt porusza się po prostej ze stałą prędkością; w każdym kluczu kierunek załamuje się, a prędkość zmienia się skokowo (schodki na wykresie). Ruch nieliniowy może wymagać bardzo wielu klatek kluczowych. Catmull-Rom przez te same klucze przechodzi przez każdy z nich z ciągłą prędkością.',
    frames: 'Klucze: {keys}; czas: {seconds} s; klatki na sekundę: {fps}; wszystkie klatki: {frames}, w tym pośrednie: {inbetweens}.',
    frameSingular: 'Klucze: {keys}; czas: {seconds} s; klatki na sekundę: 1; wszystkie klatki: {frames} — same klucze, bez klatek pośrednich.',
  },
});
