// SVG elements made in the DOM. Attribute values go in through setAttribute, text through
// textContent: nothing is ever parsed as markup.

export const SVG_NS = 'http://www.w3.org/2000/svg';

/** An SVG element with its attributes. */
export function svgEl<K extends keyof SVGElementTagNameMap>(
  name: K,
  attrs: Record<string, string | number> = {},
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  return el;
}

/**
 * A `<style>` inside an SVG: the picture's look travels with it into an exported file, where the
 * page's stylesheets do not (as Observable Plot's figures carry theirs). In the page its rules apply
 * document-wide, so they are scoped by the picture's class.
 */
export function svgStyle(css: string): SVGStyleElement {
  const el = svgEl('style');
  el.textContent = css;
  return el;
}
