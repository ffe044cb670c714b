import { describe, expect, it } from 'vitest';
import { saidOnce, saysAgain, sentences } from '../../src/app/said-once';
import { CHAPTERS } from '../../src/widgets/chapters';
import { INTRO_STRINGS } from '../../src/widgets/intro-strings';

describe('sentences', () => {
  it('splits after . ! ? before a capital, TeX or a bracket, never inside TeX', () => {
    expect(sentences('One here. Two $a. B$ there! $x$ is three? (Four.) five. Six')).toEqual(['One here.', 'Two $a. B$ there!', '$x$ is three?', '(Four.) five.', 'Six']);
    expect(sentences('Polish: zdanie. Łódź jest dalej.')).toEqual(['Polish: zdanie.', 'Łódź jest dalej.']);
    expect(sentences('e.g. this stays whole')).toEqual(['e.g. this stays whole']);
  });
});

describe('saysAgain', () => {
  it('is true when the sentence adds few words and no formula to the earlier text', () => {
    expect(saysAgain('But individual parts do not move in a constrained way to each other — to express kinematics we need to parametrize the model.', 'But individual parts do not move in a constrained way to each other: to express kinematics we need to parametrize the model.')).toBe(true);
    // The earlier text is a part of this one: it says much more.
    expect(saysAgain('Four constraints determine a cubic: asking the curve to pass through four points gives a linear system whose rows are powers of the parameter.', 'Four constraints determine a cubic.')).toBe(false);
    // The same words, but a formula the earlier text does not show.
    expect(saysAgain('Positions and tangents align, $3(P_3 - P_2) = 3(P_5 - P_4)$.', 'Positions and tangents align.')).toBe(false);
    expect(saysAgain('Positions and tangents align, $C_1$.', 'Positions and tangents align: $C_1$.')).toBe(true);
  });
});

describe('saidOnce', () => {
  it('drops the sentences already said and keeps the rest in order', () => {
    const chapter = ['Create elementary geometric objects, then rotate, translate and scale them until you define a model.'];
    const intro = 'Create elementary geometric objects, then rotate, translate and scale them until you define a model. Each object is placed by one matrix. Swap the order and the model falls apart.';
    expect(saidOnce(intro, chapter)).toBe('Each object is placed by one matrix. Swap the order and the model falls apart.');
    expect(saidOnce(intro, [])).toBe(intro);
  });

  it('on the lecture page: the modeling chapter’s intro no longer repeats its slide text, in both languages', () => {
    const modeling = CHAPTERS.find((c) => c.id === 'modeling')!;
    for (const lang of ['en', 'pl'] as const) {
      const intro = INTRO_STRINGS.transforms[lang];
      const kept = saidOnce(intro, modeling[lang].text);
      const first = sentences(modeling[lang].text[0])[0];
      expect(intro).toContain(first);
      expect(kept).not.toContain(first);
      expect(kept.length).toBeGreaterThan(intro.length / 2);
    }
  });
});
