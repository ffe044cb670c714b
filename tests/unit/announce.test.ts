import { describe, expect, it } from 'vitest';
import { plainText, texToText } from '../../src/ui/announce';
import { handleShortName, movedText } from '../../src/ui/handles';
import { STRINGS as ARM } from '../../src/widgets/arm/strings';
import { STRINGS as SCENE } from '../../src/widgets/scene-graph/strings';

describe('spoken text', () => {
  it('TeX in the lecture notation as plain text', () => {
    expect(texToText('\\mathbf{p}_0')).toBe('p0');
    expect(texToText('\\hat{\\mathbf{T}}_i')).toBe('T\u0302i');
    expect(texToText('\\vec{\\mathbf{V}}_0')).toBe('V\u20d70');
    expect(texToText('C^2')).toBe('C²');
    expect(texToText('\\alpha = 35^\\circ')).toBe('α = 35°');
    expect(texToText('T(-b)')).toBe('T(\u2212b)');
    expect(texToText('\\tfrac{1}{3}\\mathbf{v}_0')).toBe('1/3v0');
    expect(texToText('[t^3\\ t^2\\ t\\ 1] \\cdot M_H')).toBe('[t³ t² t 1] · MH');
  });

  it('strings-table sentences keep their words and lose their dollars', () => {
    expect(plainText(ARM.en['step.forearm-to-origin'])).toBe('Translate by \u2212a, bringing a to the origin.');
    expect(plainText(ARM.pl['step.shoulder-angle'])).toBe('Następnie obracamy o kąt barku \u2212β.');
    expect(plainText(SCENE.en['step.start'])).not.toMatch(/[$\\{}]/);
  });

  it("a handle's spoken name is the label before its explanation (outside parentheses)", () => {
    expect(handleShortName('Q(t), point on the curve: drag along the curve to change t')).toBe('Q(t)');
    expect(handleShortName('Q(u, v), the point on the surface: drag it')).toBe('Q(u, v)');
    expect(handleShortName('(x, y), probe point of f')).toBe('(x, y)');
    expect(handleShortName('P3, the joint (moves P4 with it)')).toBe('P3');
    expect(handleShortName('V0 tip: drag it around T0 (arrow keys turn it)')).toBe('V0 tip');
    expect(handleShortName('centre of box 1')).toBe('centre of box 1');
    expect(handleShortName('p1')).toBe('p1');
  });

  it('a move is said with its position in both languages', () => {
    expect(movedText('en', 'p1', [3, 1])).toBe('p1 at (3.00, 1.00)');
    expect(movedText('pl', 'S, położenie barku', [-0.004, -1.5])).toBe('S w punkcie (0.00, \u22121.50)');
    expect(movedText('en', 'P2, control point of the curve', [1, 2, -3.25])).toBe('P2 at (1.00, 2.00, \u22123.25)');
  });
});
