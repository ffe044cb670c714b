import { defineStrings } from '../../ui/i18n';

/**
 * The keyframes widget's strings for its key panel (key-panel.ts: handle types, easing presets, the
 * Kochanek–Bartels sliders and formula), apart from strings.ts so they load with it: an embed's JavaScript
 * has a budget. Checked like every table (tests/unit/shared-parts.test.ts).
 */
export const PANEL_STRINGS = defineStrings({
  en: {
    tension: 'Tension',
    continuity: 'Continuity',
    bias: 'Bias',
    handles: 'Handles',
    handlesLabel: 'Handle type of the selected keys (their Bezier handles)',
    'handle.free': 'Free',
    'handle.aligned': 'Aligned',
    'handle.vector': 'Vector',
    'handle.auto': 'Auto',
    'handle.auto-clamped': 'Auto Clamped',
    ease: 'Ease out of the key:',
    'ease.linear': 'Linear',
    'ease.ease-in': 'Ease in',
    'ease.ease-out': 'Ease out',
    'ease.ease-in-out': 'Ease in-out',
    easeLabel: '{preset}: the timing of the segment out of the selected keys',
    tcbTitle: 'Kochanek–Bartels tangents at the selected key',
    tcbTex: '\\begin{aligned} d^{+}_k &= \\tfrac{(1-T)(1+B)(1+C)}{2}\\,(p_k - p_{k-1}) + \\tfrac{(1-T)(1-B)(1-C)}{2}\\,(p_{k+1} - p_k) \\\\ d^{-}_k &= \\tfrac{(1-T)(1+B)(1-C)}{2}\\,(p_k - p_{k-1}) + \\tfrac{(1-T)(1-B)(1+C)}{2}\\,(p_{k+1} - p_k) \\end{aligned}',
    tcbOut: 'leaving, d⁺',
    tcbIn: 'arriving, d⁻',
    tcbNumbers: '{side}: {a} · ({dPrev}) + {b} · ({dNext}) = {d}, slope {slope} per frame',
  },
  pl: {
    tension: 'Napięcie',
    continuity: 'Ciągłość',
    bias: 'Odchylenie',
    handles: 'Uchwyty',
    handlesLabel: 'Typ uchwytów wybranych kluczy (ich uchwytów Béziera)',
    'handle.free': 'Swobodne',
    'handle.aligned': 'Wyrównane',
    'handle.vector': 'Wektorowe',
    'handle.auto': 'Automatyczne',
    'handle.auto-clamped': 'Automatyczne ograniczone',
    ease: 'Wygładzanie po kluczu:',
    'ease.linear': 'Liniowo',
    'ease.ease-in': 'Łagodny start',
    'ease.ease-out': 'Łagodne hamowanie',
    'ease.ease-in-out': 'Łagodnie w obie strony',
    easeLabel: '{preset}: rozkład w czasie odcinka po wybranych kluczach',
    tcbTitle: 'Styczne Kochanka–Bartelsa w wybranym kluczu',
    tcbTex: '\\begin{aligned} d^{+}_k &= \\tfrac{(1-T)(1+B)(1+C)}{2}\\,(p_k - p_{k-1}) + \\tfrac{(1-T)(1-B)(1-C)}{2}\\,(p_{k+1} - p_k) \\\\ d^{-}_k &= \\tfrac{(1-T)(1+B)(1-C)}{2}\\,(p_k - p_{k-1}) + \\tfrac{(1-T)(1-B)(1+C)}{2}\\,(p_{k+1} - p_k) \\end{aligned}',
    tcbOut: 'wychodząca, d⁺',
    tcbIn: 'wchodząca, d⁻',
    tcbNumbers: '{side}: {a} · ({dPrev}) + {b} · ({dNext}) = {d}, nachylenie {slope} na klatkę',
  },
});
