import { defineStrings } from '../../ui/i18n';

/**
 * The step sentences are the slides' ("Making an Arm: Step 1 … Last Step"), keyed by the core's step ids
 * (src/core/arm.ts). Step 5 says "by −b, bringing b to the origin": the slide's "−a … a" is a slip, since
 * the shoulder pivot is b (the note `step5Note` says so on screen).
 */
export const STRINGS = defineStrings({
  en: {
    title: 'Making an articulated arm, step by step',
    summary: 'Replay the seven steps that build the arm A = T(S)·R(−β)·T(−b)·T(c)·R(α)·T(−a); then pose it with S, α, β.',
    intro:
      'A minimal 2D jointed object: two pieces, A (“forearm”) and B (“upper arm”); point $c$ on B is attached to point $a$ on A (“elbow”). The parameters are the shoulder position $S$ (where $b$ winds up), the shoulder angle $\\beta$ (A and B rotate together about $b$) and the elbow angle $\\alpha$ (A rotates about $a = c$). Step through the construction, then drag $S$, $\\alpha$ and $\\beta$.',
    state: 'The arm at construction step {i} of {n}: shoulder S at {S}, elbow angle α = {alpha}°, shoulder angle β = {beta}°; a {a}, b {b}, c {c}.',
    description:
      'Two rounded pieces, the forearm A and the upper arm B, with their points a, b and c, moved by the seven transformations of the slides one step at a time; the products so far for A and B are written out as matrices with the current numbers.',
    viewTitle: 'The arm — drag $S$, the $\\alpha$ handle on A and the $\\beta$ handle on B',
    viewLabel: 'Arm view: the forearm A and the upper arm B with the points a, b, c; drag S, the elbow angle handle and the shoulder angle handle',
    stepsLabel: 'Arm construction step',
    'step.start': 'Start with A and B in their untransformed configurations ($B$ is hiding behind $A$). First apply a series of transformations to A.',
    'step.forearm-to-origin': 'Translate by $-a$, bringing $a$ to the origin.',
    'step.elbow-angle': 'Next, rotate A by the “elbow” angle $\\alpha$.',
    'step.elbow-joint': 'Translate A to form the elbow joint: $a$ meets $c$.',
    'step.shoulder-to-origin': 'Translate both objects by $-b$, bringing $b$ to the origin (A and B move together).',
    'step.shoulder-angle': 'Next rotate by the shoulder angle $-\\beta$.',
    'step.shoulder-position': 'Finally, translate by the shoulder position $S$, bringing the arm to its final position.',
    step5Note: 'The slide says “translate both by $-a$, bringing $a$ to the origin”; the shoulder pivot is $b$, so this step is $T(-b)$ (with $-a$, $b$ would not end at $S$).',
    S: 'S, shoulder position',
    alphaHandle: 'α, elbow angle: drag around the elbow',
    betaHandle: 'β, shoulder angle: drag around the shoulder',
    a: 'a, elbow point on A',
    b: 'b, shoulder point on B',
    c: 'c, elbow point on B',
    alphaSlider: 'α, elbow angle in degrees',
    betaSlider: 'β, shoulder angle in degrees',
    edit: 'Edit structure ($a$, $b$, $c$)',
    editHint: 'Structural constants: drag $a$ on A, $b$ and $c$ on B (the pieces are shown untransformed, as in step 1).',
    reset: 'Reset',
    resetLabel: 'Reset the arm to its starting configuration',
    formulaLabel: 'The products so far: A, the forearm, and B, the upper arm, as 3 by 3 matrices: the new step’s matrix times the product before it',
    caption:
      '$S$, $\\alpha$, $\\beta$ are parameters of the model; $a$, $b$ and $c$ are structural constants. Matrices act on column vectors $[x\\ y\\ 1]^T$, so the transformation written rightmost acts first.',
  },
  pl: {
    title: 'Budowa ramienia przegubowego krok po kroku',
    summary: 'Odtwórz siedem kroków budujących ramię A = T(S)·R(−β)·T(−b)·T(c)·R(α)·T(−a); potem ustawiaj je przez S, α, β.',
    intro:
      'Najprostszy obiekt przegubowy 2D: dwie części, A („przedramię”) i B („ramię”); punkt $c$ na B łączy się z punktem $a$ na A („łokieć”). Parametry to położenie barku $S$ (tam trafia $b$), kąt barku $\\beta$ (A i B obracają się razem wokół $b$) i kąt łokcia $\\alpha$ (A obraca się wokół $a = c$). Przejdź przez konstrukcję krok po kroku, a potem przeciągaj $S$, $\\alpha$ i $\\beta$.',
    state: 'Ramię w kroku budowy {i} z {n}: bark S w {S}, kąt łokcia α = {alpha}°, kąt barku β = {beta}°; a {a}, b {b}, c {c}.',
    description:
      'Dwie zaokrąglone części, przedramię A i ramię B, z punktami a, b i c, przesuwane siedmioma przekształceniami ze slajdów, krok po kroku; dotychczasowe iloczyny dla A i B są wypisane jako macierze z bieżącymi liczbami.',
    viewTitle: 'Ramię — przeciągaj $S$, uchwyt $\\alpha$ na A i uchwyt $\\beta$ na B',
    viewLabel: 'Widok ramienia: przedramię A i ramię B z punktami a, b, c; przeciągaj S, uchwyt kąta łokcia i uchwyt kąta barku',
    stepsLabel: 'Krok budowy ramienia',
    'step.start': 'Zaczynamy od A i B w położeniu wyjściowym, bez przekształceń ($B$ chowa się za $A$). Najpierw stosujemy ciąg przekształceń do A.',
    'step.forearm-to-origin': 'Przesuwamy o $-a$, przenosząc $a$ do początku układu.',
    'step.elbow-angle': 'Następnie obracamy A o kąt „łokcia” $\\alpha$.',
    'step.elbow-joint': 'Przesuwamy A, tworząc staw łokciowy: $a$ spotyka się z $c$.',
    'step.shoulder-to-origin': 'Przesuwamy oba obiekty o $-b$, przenosząc $b$ do początku układu (A i B poruszają się razem).',
    'step.shoulder-angle': 'Następnie obracamy o kąt barku $-\\beta$.',
    'step.shoulder-position': 'Na koniec przesuwamy o położenie barku $S$, ustawiając ramię w położeniu końcowym.',
    step5Note: 'Slajd mówi „przesuń oba o $-a$, przenosząc $a$ do początku układu”; osią barku jest $b$, więc ten krok to $T(-b)$ (przy $-a$ punkt $b$ nie trafiłby do $S$).',
    S: 'S, położenie barku',
    alphaHandle: 'α, kąt łokcia: przeciągaj wokół łokcia',
    betaHandle: 'β, kąt barku: przeciągaj wokół barku',
    a: 'a, punkt łokcia na A',
    b: 'b, punkt barku na B',
    c: 'c, punkt łokcia na B',
    alphaSlider: 'α, kąt łokcia w stopniach',
    betaSlider: 'β, kąt barku w stopniach',
    edit: 'Edycja struktury ($a$, $b$, $c$)',
    editHint: 'Stałe strukturalne: przeciągaj $a$ na A oraz $b$ i $c$ na B (części są pokazane bez przekształceń, jak w kroku 1).',
    reset: 'Resetuj',
    resetLabel: 'Przywróć początkowe ustawienie ramienia',
    formulaLabel: 'Dotychczasowe iloczyny: A, przedramię, i B, ramię, jako macierze 3 na 3: macierz nowego kroku razy iloczyn sprzed niego',
    caption:
      '$S$, $\\alpha$, $\\beta$ to parametry modelu; $a$, $b$ i $c$ to stałe strukturalne. Macierze działają na wektory kolumnowe $[x\\ y\\ 1]^T$, więc przekształcenie zapisane najbardziej na prawo działa pierwsze.',
  },
});
