import { defineStrings } from '../../ui/i18n';

/**
 * The ribbon's strings for its parts that load on first use (banking: roll-editor.ts; the three.js option:
 * three-option.ts), apart from strings.ts so they load with them: an embed's JavaScript has a budget.
 * Checked like every table (tests/unit/shared-parts.test.ts).
 */
export const BANKING_STRINGS = defineStrings({
  en: {
    rollTitle: 'Bank: roll $\\varphi$ about $\\hat{\\mathbf{T}}$ over $s/L$ in %',
    rollLabel: 'The roll angle over arc length: draggable keys (arrow keys move the focused key, Delete removes it)',
    rollChannel: 'roll phi',
    rollKey: '{channel} key at s/L = {frame} %, {value}',
    rollHelp: 'Arrow keys: ← → 1 % of the length (Shift 10 %), ↑ ↓ the angle (Shift further, Alt finer); Delete removes the key.',
    addRollKey: '+ Key',
    addRollKeyLabel: 'Add a roll key where the camera is (or in the widest gap), at the roll there',
    lastRollKey: 'The roll needs at least one key: switch banking off instead.',
    maxRollKeys: 'At most {n} roll keys.',
    bankNote:
      'Banking: every $\\vec{\\mathbf{V}}$ turned about its $\\hat{\\mathbf{T}}$ by $\\varphi(s)$ — a road\'s bank, a rail\'s cant, a camera\'s roll. Between the keys $\\varphi$ is a cubic with Catmull-Rom slopes (through every key, no jump in the rate of roll); on a closed loop it repeats, so the seam stays closed.',
  },
  pl: {
    rollTitle: 'Przechył: obrót $\\varphi$ wokół $\\hat{\\mathbf{T}}$ względem $s/L$ w %',
    rollLabel: 'Kąt przechyłu względem długości łuku: przeciągane klucze (strzałki przesuwają wybrany klucz, Delete go usuwa)',
    rollChannel: 'przechył phi',
    rollKey: '{channel}: klucz w s/L = {frame} %, {value}',
    rollHelp: 'Strzałki: ← → o 1 % długości (Shift o 10 %), ↑ ↓ kąt (Shift dalej, Alt dokładniej); Delete usuwa klucz.',
    addRollKey: '+ Klucz',
    addRollKeyLabel: 'Dodaj klucz przechyłu w miejscu kamery (albo w najszerszej luce), z przechyłem, jaki tam jest',
    lastRollKey: 'Przechył potrzebuje co najmniej jednego klucza: wyłącz przechył.',
    maxRollKeys: 'Najwyżej {n} kluczy przechyłu.',
    bankNote:
      'Przechył: każda $\\vec{\\mathbf{V}}$ obrócona wokół swojej $\\hat{\\mathbf{T}}$ o $\\varphi(s)$ — przechyłka drogi, toru, obrót kamery. Między kluczami $\\varphi$ jest sześcienna o nachyleniach Catmulla-Roma (przez każdy klucz, bez skoku prędkości obrotu); na krzywej zamkniętej powtarza się, więc szew pozostaje zamknięty.',
  },
});

export const THREE_STRINGS = defineStrings({
  en: {
    threeNote:
      'three.js computeFrenetFrames is not a Frenet frame: it takes the first normal from the coordinate axis along which $\\hat{\\mathbf{T}}_0$ is smallest, transports it like $\\vec{\\mathbf{V}}_{i+1} = \\mathbf{R}(\\hat{\\mathbf{B}}, \\theta)\\,\\vec{\\mathbf{V}}_i$, and on a closed curve spreads the closing twist evenly over its samples.',
  },
  pl: {
    threeNote:
      'three.js computeFrenetFrames nie jest ramką Freneta: pierwszą normalną bierze z osi układu, wzdłuż której $\\hat{\\mathbf{T}}_0$ jest najmniejsza, przenosi ją jak $\\vec{\\mathbf{V}}_{i+1} = \\mathbf{R}(\\hat{\\mathbf{B}}, \\theta)\\,\\vec{\\mathbf{V}}_i$, a na krzywej zamkniętej rozkłada skręt zamykający równo na swoje próbki.',
  },
});
