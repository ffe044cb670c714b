import { defineStrings } from '../../ui/i18n';

/** The slide's pseudo-code lines that read the same in every language. */
const CODE = {
  codeFor: '$\\textbf{for}\\ i \\leftarrow 0\\ \\textbf{to}\\ N - 1\\ \\textbf{step}\\ 1$',
  codeCross: '$\\vec{\\mathbf{B}} \\leftarrow \\hat{\\mathbf{T}}_i \\times \\hat{\\mathbf{T}}_{i+1}$;',
  codeIf: '$\\textbf{if}\\ \\|\\vec{\\mathbf{B}}\\| = 0\\ \\textbf{then}$',
  codeKeep: '$\\vec{\\mathbf{V}}_{i+1} \\leftarrow \\vec{\\mathbf{V}}_i$;',
  codeElse: '$\\textbf{else}$',
  codeNormalize: '$\\hat{\\mathbf{B}} \\leftarrow \\vec{\\mathbf{B}} / \\|\\vec{\\mathbf{B}}\\|$;',
  codeTheta: '$\\theta \\leftarrow \\arccos(\\hat{\\mathbf{T}}_i \\cdot \\hat{\\mathbf{T}}_{i+1})$;',
  codeThetaComment: '// $0 \\le \\theta \\le \\pi$',
  codeRotate: '$\\vec{\\mathbf{V}}_{i+1} \\leftarrow \\mathbf{R}(\\hat{\\mathbf{B}}, \\theta) * \\vec{\\mathbf{V}}_i$;',
  codeEndIf: '$\\textbf{end if}$',
  codeEndFor: '$\\textbf{end for}$',
} as const;

export const STRINGS = defineStrings({
  en: {
    ...CODE,
    title: 'Parallel transport frames, step by step',
    summary: 'The slide’s algorithm (Hanson and Ma 1995) replayed on an editable 3D curve: unit tangents T̂ᵢ, V⃗₀ ⊥ T̂₀ set by dragging, then B⃗, θ and V⃗ᵢ₊₁ = R(B̂, θ)·V⃗ᵢ line by line.',
    intro:
      'Parallel transport (Hanson and Ma, “Parallel Transport Approach to Curve Framing”, 1995 — the slide’s “Hansen et al.”) carries a normal along the curve without twisting it: from one unit tangent $\\hat{\\mathbf{T}}_i$ to the next it rotates $\\vec{\\mathbf{V}}_i$ about $\\vec{\\mathbf{B}} = \\hat{\\mathbf{T}}_i \\times \\hat{\\mathbf{T}}_{i+1}$ by the angle $\\theta$ between them — exactly the rotation that takes $\\hat{\\mathbf{T}}_i$ to $\\hat{\\mathbf{T}}_{i+1}$ — and where the tangent does not turn ($\\|\\vec{\\mathbf{B}}\\| = 0$) it keeps it.',
    state: 'An open B-spline curve in space with {n} control points; a frame transported along it through {frames} samples, its first normal turned by φ = {phi}°; construction step {step}.',
    stateClosed: 'A closed B-spline curve in space with {n} control points; a frame transported along it through {frames} samples, its first normal turned by φ = {phi}°; construction step {step}.',
    description:
      'A 3D view of a B-spline with draggable control points, N + 1 samples with their unit tangents, the initial normal V0 as a draggable arrow around T0, and, step by step, the axis B, the angle theta and each transported normal; beside it the slide’s pseudo-code with the current line highlighted and a step player; below, the current numbers.',
    viewTitle: 'Transporting $\\vec{\\mathbf{V}}$ along $\\hat{\\mathbf{T}}_0, \\dots, \\hat{\\mathbf{T}}_N$ — drag $P_i$ or the tip of $\\vec{\\mathbf{V}}_0$',
    viewLabel: 'Parallel transport view: the curve, its control points, the sampled unit tangents and the transported normals; drag the tip of V0 around T0',
    v0Tip: 'V0 tip: drag it around T0 (arrow keys turn it)',
    samples: 'N, the number of steps (N + 1 samples)',
    phiLabel: 'φ₀, the angle of V0 about T0 from the Frenet normal, in degrees',
    stepsLabel: 'Parallel transport step',
    codeLabel: 'The slide’s algorithm, with the lines of the current step highlighted',
    inputStep: 'INPUT: the unit tangents $\\hat{\\mathbf{T}}_0 \\dots \\hat{\\mathbf{T}}_{{N}}$ at the samples and $\\vec{\\mathbf{V}}_0 \\perp \\hat{\\mathbf{T}}_0$ (drag its tip).',
    crossStep: '$i = {i}$: $\\vec{\\mathbf{B}} \\leftarrow \\hat{\\mathbf{T}}_{{i}} \\times \\hat{\\mathbf{T}}_{{j}}$, the axis the tangent turns about.',
    angleStep: '$i = {i}$: if $\\|\\vec{\\mathbf{B}}\\| = 0$ keep $\\vec{\\mathbf{V}}$; else $\\hat{\\mathbf{B}} \\leftarrow \\vec{\\mathbf{B}}/\\|\\vec{\\mathbf{B}}\\|$ and $\\theta \\leftarrow \\arccos(\\hat{\\mathbf{T}}_{{i}} \\cdot \\hat{\\mathbf{T}}_{{j}})$.',
    rotateStep: '$i = {i}$: $\\vec{\\mathbf{V}}_{{j}} \\leftarrow \\mathbf{R}(\\hat{\\mathbf{B}}, \\theta)\\,\\vec{\\mathbf{V}}_{{i}}$ (or $\\vec{\\mathbf{V}}_{{j}} \\leftarrow \\vec{\\mathbf{V}}_{{i}}$ when $\\|\\vec{\\mathbf{B}}\\| = 0$).',
    outputStep: 'OUTPUT: the parallel-transported normals $\\vec{\\mathbf{V}}_1 \\dots \\vec{\\mathbf{V}}_{{N}}$, each $\\perp \\hat{\\mathbf{T}}_i$.',
    codeInput: 'INPUT: (1) unit tangent vectors $\\{\\hat{\\mathbf{T}}_i\\}$, $i = 0, \\dots, N$; (2) an initial normal $\\vec{\\mathbf{V}}_0 \\perp \\hat{\\mathbf{T}}_0$',
    codeRotateComment: '// rotate by angle $\\theta$ about $\\hat{\\mathbf{B}}$',
    codeOutput: 'OUTPUT: parallel-transported normals $\\{\\vec{\\mathbf{V}}_i\\}$, $i = 1, \\dots, N$, $\\vec{\\mathbf{V}}_i \\perp \\hat{\\mathbf{T}}_i$',
    formulaLabel: 'The current step: i, the cross product B, its length, the angle theta, and the normals V i and V i plus 1',
    caption:
      'The slide cites “Hansen et al. 1995”: the paper is A. J. Hanson and H. Ma, “Parallel Transport Approach to Curve Framing” (1995). Tangents in red, transported normals in purple, $\\vec{\\mathbf{B}}$ in blue; $\\mathbf{R}(\\hat{\\mathbf{B}}, \\theta)$ is the rotation by $\\theta$ about $\\hat{\\mathbf{B}}$ (Rodrigues’ formula).',
    reset: 'Reset',
    resetLabel: 'Reset the widget to its starting curve, V0 and step',
    zeroBranch: '$\\|\\vec{\\mathbf{B}}\\| = 0$: the tangent does not turn here, so $\\vec{\\mathbf{V}}$ is kept.',
  },
  pl: {
    ...CODE,
    title: 'Ramka transportu równoległego krok po kroku',
    summary: 'Algorytm ze slajdu (Hanson i Ma 1995) odtwarzany na edytowalnej krzywej 3D: jednostkowe styczne T̂ᵢ, V⃗₀ ⊥ T̂₀ ustawiany przeciąganiem, potem B⃗, θ i V⃗ᵢ₊₁ = R(B̂, θ)·V⃗ᵢ linia po linii.',
    intro:
      'Transport równoległy (Hanson i Ma, „Parallel Transport Approach to Curve Framing”, 1995 — na slajdzie „Hansen et al.”) przenosi normalną wzdłuż krzywej bez skręcania jej: od jednej jednostkowej stycznej $\\hat{\\mathbf{T}}_i$ do następnej obraca $\\vec{\\mathbf{V}}_i$ wokół $\\vec{\\mathbf{B}} = \\hat{\\mathbf{T}}_i \\times \\hat{\\mathbf{T}}_{i+1}$ o kąt $\\theta$ między nimi — dokładnie tym obrotem, który przeprowadza $\\hat{\\mathbf{T}}_i$ na $\\hat{\\mathbf{T}}_{i+1}$ — a tam, gdzie styczna się nie obraca ($\\|\\vec{\\mathbf{B}}\\| = 0$), zostawia ją bez zmian.',
    state: 'Otwarta krzywa B-sklejana w przestrzeni o {n} punktach kontrolnych; reper przenoszony wzdłuż niej przez {frames} próbek, pierwsza normalna obrócona o φ = {phi}°; krok konstrukcji {step}.',
    stateClosed: 'Zamknięta krzywa B-sklejana w przestrzeni o {n} punktach kontrolnych; reper przenoszony wzdłuż niej przez {frames} próbek, pierwsza normalna obrócona o φ = {phi}°; krok konstrukcji {step}.',
    description:
      'Widok 3D B-sklejanej krzywej z przeciąganymi punktami kontrolnymi, N + 1 próbek z jednostkowymi stycznymi, początkowa normalna V0 jako strzałka przeciągana wokół T0, a krok po kroku oś B, kąt theta i każda przeniesiona normalna; obok pseudokod ze slajdu z wyróżnioną bieżącą linią i odtwarzacz kroków; poniżej bieżące liczby.',
    viewTitle: 'Przenoszenie $\\vec{\\mathbf{V}}$ wzdłuż $\\hat{\\mathbf{T}}_0, \\dots, \\hat{\\mathbf{T}}_N$ — przeciągaj $P_i$ lub koniec $\\vec{\\mathbf{V}}_0$',
    viewLabel: 'Widok transportu równoległego: krzywa, jej punkty kontrolne, próbkowane jednostkowe styczne i przeniesione normalne; przeciągnij koniec V0 wokół T0',
    v0Tip: 'Koniec V0: przeciągnij go wokół T0 (strzałki go obracają)',
    samples: 'N, liczba kroków (N + 1 próbek)',
    phiLabel: 'φ₀, kąt V0 wokół T0 od normalnej Freneta, w stopniach',
    stepsLabel: 'Krok transportu równoległego',
    codeLabel: 'Algorytm ze slajdu z wyróżnionymi liniami bieżącego kroku',
    inputStep: 'WEJŚCIE: jednostkowe styczne $\\hat{\\mathbf{T}}_0 \\dots \\hat{\\mathbf{T}}_{{N}}$ w próbkach oraz $\\vec{\\mathbf{V}}_0 \\perp \\hat{\\mathbf{T}}_0$ (przeciągnij jej koniec).',
    crossStep: '$i = {i}$: $\\vec{\\mathbf{B}} \\leftarrow \\hat{\\mathbf{T}}_{{i}} \\times \\hat{\\mathbf{T}}_{{j}}$, oś, wokół której obraca się styczna.',
    angleStep: '$i = {i}$: jeśli $\\|\\vec{\\mathbf{B}}\\| = 0$, zostaw $\\vec{\\mathbf{V}}$; w przeciwnym razie $\\hat{\\mathbf{B}} \\leftarrow \\vec{\\mathbf{B}}/\\|\\vec{\\mathbf{B}}\\|$ i $\\theta \\leftarrow \\arccos(\\hat{\\mathbf{T}}_{{i}} \\cdot \\hat{\\mathbf{T}}_{{j}})$.',
    rotateStep: '$i = {i}$: $\\vec{\\mathbf{V}}_{{j}} \\leftarrow \\mathbf{R}(\\hat{\\mathbf{B}}, \\theta)\\,\\vec{\\mathbf{V}}_{{i}}$ (lub $\\vec{\\mathbf{V}}_{{j}} \\leftarrow \\vec{\\mathbf{V}}_{{i}}$, gdy $\\|\\vec{\\mathbf{B}}\\| = 0$).',
    outputStep: 'WYJŚCIE: przeniesione równolegle normalne $\\vec{\\mathbf{V}}_1 \\dots \\vec{\\mathbf{V}}_{{N}}$, każda $\\perp \\hat{\\mathbf{T}}_i$.',
    codeInput: 'WEJŚCIE: (1) jednostkowe wektory styczne $\\{\\hat{\\mathbf{T}}_i\\}$, $i = 0, \\dots, N$; (2) początkowa normalna $\\vec{\\mathbf{V}}_0 \\perp \\hat{\\mathbf{T}}_0$',
    codeRotateComment: '// obrót o kąt $\\theta$ wokół $\\hat{\\mathbf{B}}$',
    codeOutput: 'WYJŚCIE: przeniesione równolegle normalne $\\{\\vec{\\mathbf{V}}_i\\}$, $i = 1, \\dots, N$, $\\vec{\\mathbf{V}}_i \\perp \\hat{\\mathbf{T}}_i$',
    formulaLabel: 'Bieżący krok: i, iloczyn wektorowy B, jego długość, kąt theta oraz normalne V i i V i plus 1',
    caption:
      'Slajd cytuje „Hansen et al. 1995”: chodzi o pracę A. J. Hansona i H. Ma, „Parallel Transport Approach to Curve Framing” (1995). Styczne czerwone, przeniesione normalne fioletowe, $\\vec{\\mathbf{B}}$ niebieski; $\\mathbf{R}(\\hat{\\mathbf{B}}, \\theta)$ to obrót o $\\theta$ wokół $\\hat{\\mathbf{B}}$ (wzór Rodriguesa).',
    reset: 'Resetuj',
    resetLabel: 'Przywróć początkową krzywą, V0 i krok',
    zeroBranch: '$\\|\\vec{\\mathbf{B}}\\| = 0$: styczna się tu nie obraca, więc $\\vec{\\mathbf{V}}$ zostaje bez zmian.',
  },
});
