import { defineStrings } from '../../ui/i18n';
import { HAMMER_PART_NAMES } from '../hammer-part-names';

/**
 * `{part}` is a part's name, `{product}` the TeX of the matrix a push puts on top. The code panel quotes
 * the slide's `renderMesh` exactly (src/widgets/scene-graph/index.ts); these strings only describe it.
 */
export const STRINGS = defineStrings({
  en: {
    title: 'Scene graph: drawing with a matrix stack',
    summary: 'Step through renderMesh on the robot hammer’s scene graph: push, draw, pop, with the matrix stack and the code line.',
    intro:
      'A scene graph can be modelled as a stack: down the graph is a push operation, up the graph a pop operation. The slide’s recursive $\\texttt{renderMesh}$ keeps the stack on the call stack: it draws a mesh with the matrix on top, then calls itself for every sub-mesh with that sub-mesh’s transform combined with its own. Step through it on the robot hammer (base, lower arm, upper arm, hammer).',
    state: 'The robot hammer\'s scene graph traversed with a matrix stack, step {i} of {n}; the base at x = {x}.',
    stateSlide: 'The robot hammer\'s scene graph traversed with a matrix stack in the slide\'s order (local · parent), step {i} of {n}; the base at x = {x}.',
    description:
      'The robot hammer in 3D beside its scene graph, the matrix stack as a row of labelled 4 by 4 matrices with their numbers, and the renderMesh code with the line being run highlighted; each step pushes a matrix, draws a part (it lights up at its world pose) or pops a matrix.',
    viewTitle: 'Robot hammer — drag to orbit; faint: where each part belongs',
    viewLabel: 'Robot hammer 3D view: drag to orbit the camera; the part being drawn lights up',
    treeTitle: 'Scene graph',
    treeLabel: 'Scene graph of the robot hammer: base, lower arm, upper arm, hammer',
    onStack: 'on the stack',
    drawn: 'drawn',
    stackTitle: 'Matrix stack, bottom → top',
    stackLabel: 'The matrix stack from bottom to top, each matrix with the parts it combines',
    world: 'start',
    top: 'top',
    codeTitleFixed: '$\\texttt{renderMesh}$, corrected for column vectors',
    codeTitleSlide: '$\\texttt{renderMesh}$ as on the slide (Scene Graph, OpenGL 3.0+)',
    codeLabel: 'The renderMesh function, with the line being run highlighted',
    changedMark: '≠ slide',
    codeNoteFixed: 'The slide writes $\\texttt{subMeshTransform * transform}$ and calls $\\texttt{getSubMesh()}$ without its index $\\texttt{i}$.',
    codeNoteSlide: 'With column vectors ($p\' = M\\,p$) a sub-mesh’s world matrix is $\\texttt{transform * subMeshTransform}$: parent · local.',
    stepsLabel: 'Traversal step',
    'step.start': 'Start: $\\texttt{renderMesh(I, base)}$ is about to be called; nothing is on the stack but the starting matrix $I$.',
    'step.push': 'Push — down the graph to the {part}: $\\texttt{renderMesh}$ is entered with $M = {product}$ on top of the stack.',
    'step.draw': 'Draw: $\\texttt{mesh->draw(transform)}$ draws the {part} with the matrix on top of the stack.',
    'step.pop': 'Pop — up the graph: $\\texttt{renderMesh}$ for the {part} returns and its matrix leaves the stack.',
    ...HAMMER_PART_NAMES.en,
    slideOrder: 'The slide’s order: $\\texttt{subMeshTransform * transform}$ ($L \\cdot M$)',
    baseX: 'Translate the base by (x, 0, 0), x in world units',
    wrong:
      'The slide’s order puts the parts in the wrong place: each part is placed by $L \\cdot P$ ($P$: its parent’s matrix), so the parent’s transform acts first, in the part’s own frame (solid: as drawn; faint: where $P \\cdot L$ puts it).',
    reset: 'Reset',
    resetLabel: 'Reset the traversal and the robot hammer',
    caption:
      'Matrices act on column vectors, $p\' = M\\,p$: a part’s world matrix is its parent’s $P$ times its local one, $M = P \\cdot L$. The slide’s $\\texttt{subMeshTransform * transform}$ is the order for row vectors ($p\' = p\\,M$).',
  },
  pl: {
    title: 'Graf sceny: rysowanie ze stosem macierzy',
    summary: 'Przejdź krok po kroku przez renderMesh na grafie sceny robota z młotkiem: push, draw, pop, ze stosem macierzy i wierszem kodu.',
    intro:
      'Graf sceny można modelować jako stos: w dół grafu to operacja push, w górę grafu — pop. Rekurencyjna funkcja $\\texttt{renderMesh}$ ze slajdu trzyma ten stos na stosie wywołań: rysuje siatkę z macierzą ze szczytu stosu, a potem wywołuje się dla każdej podsiatki z przekształceniem tej podsiatki złożonym z własnym. Przejdź przez nią na robocie z młotkiem (podstawa, dolne ramię, górne ramię, młotek).',
    state: 'Graf sceny robota z młotkiem przechodzony ze stosem macierzy, krok {i} z {n}; podstawa w x = {x}.',
    stateSlide: 'Graf sceny robota z młotkiem przechodzony ze stosem macierzy w kolejności ze slajdu (lokalna · rodzica), krok {i} z {n}; podstawa w x = {x}.',
    description:
      'Robot z młotkiem w 3D obok swojego grafu sceny, stos macierzy jako rząd opisanych macierzy 4 na 4 z liczbami oraz kod renderMesh z podświetlonym wykonywanym wierszem; każdy krok wkłada macierz na stos, rysuje część (podświetla się w swoim położeniu w świecie) albo zdejmuje macierz ze stosu.',
    viewTitle: 'Robot z młotkiem — przeciągnij, by obrócić kamerę; blade: gdzie należy każda część',
    viewLabel: 'Widok 3D robota z młotkiem: przeciągnij, by obrócić kamerę; rysowana część się podświetla',
    treeTitle: 'Graf sceny',
    treeLabel: 'Graf sceny robota z młotkiem: podstawa, dolne ramię, górne ramię, młotek',
    onStack: 'na stosie',
    drawn: 'narysowana',
    stackTitle: 'Stos macierzy, od dołu → do szczytu',
    stackLabel: 'Stos macierzy od dołu do szczytu, każda macierz z częściami, które składa',
    world: 'start',
    top: 'szczyt',
    codeTitleFixed: '$\\texttt{renderMesh}$, poprawiona dla wektorów kolumnowych',
    codeTitleSlide: '$\\texttt{renderMesh}$ jak na slajdzie (Scene Graph, OpenGL 3.0+)',
    codeLabel: 'Funkcja renderMesh z podświetlonym wykonywanym wierszem',
    changedMark: '≠ slajd',
    codeNoteFixed: 'Slajd pisze $\\texttt{subMeshTransform * transform}$ i wywołuje $\\texttt{getSubMesh()}$ bez indeksu $\\texttt{i}$.',
    codeNoteSlide: 'Dla wektorów kolumnowych ($p\' = M\\,p$) macierz świata podsiatki to $\\texttt{transform * subMeshTransform}$: rodzic · lokalna.',
    stepsLabel: 'Krok przejścia grafu',
    'step.start': 'Start: za chwilę wywołanie $\\texttt{renderMesh(I, base)}$; na stosie jest tylko macierz początkowa $I$.',
    'step.push': 'Push — w dół grafu do części „{part}”: wejście do $\\texttt{renderMesh}$ z $M = {product}$ na szczycie stosu.',
    'step.draw': 'Draw: $\\texttt{mesh->draw(transform)}$ rysuje część „{part}” z macierzą ze szczytu stosu.',
    'step.pop': 'Pop — w górę grafu: $\\texttt{renderMesh}$ dla części „{part}” wraca, a jej macierz schodzi ze stosu.',
    ...HAMMER_PART_NAMES.pl,
    slideOrder: 'Kolejność ze slajdu: $\\texttt{subMeshTransform * transform}$ ($L \\cdot M$)',
    baseX: 'Przesuń podstawę o (x, 0, 0), x w jednostkach świata',
    wrong:
      'Kolejność ze slajdu stawia części w złych miejscach: każda część jest ustawiana przez $L \\cdot P$ ($P$: macierz jej rodzica), więc przekształcenie rodzica działa pierwsze, w układzie samej części (pełne: jak narysowane; blade: gdzie stawia je $P \\cdot L$).',
    reset: 'Resetuj',
    resetLabel: 'Przywróć początek przejścia i robota',
    caption:
      'Macierze działają na wektory kolumnowe, $p\' = M\\,p$: macierz świata części to macierz rodzica $P$ razy jej lokalna, $M = P \\cdot L$. Zapis ze slajdu $\\texttt{subMeshTransform * transform}$ to kolejność dla wektorów wierszowych ($p\' = p\\,M$).',
  },
});
