// Reading the JSON blob the C++ side embeds in a page (<script type="application/json" id="knotspan-data">).
// Bulk arrays come as base64 of little-endian float32 / int32 (the writer and every browser this runs in are
// little-endian), a third of the size of decimal text.

export function pageData() {
  const node = document.getElementById('knotspan-data');
  return node ? JSON.parse(node.textContent) : null;
}

function bytes(b64) {
  const s = atob(b64 || '');
  const u = new Uint8Array(s.length);
  for (let i = 0; i < s.length; ++i) u[i] = s.charCodeAt(i);
  return u.buffer;
}

export const float32s = (b64) => new Float32Array(bytes(b64));
export const int32s = (b64) => new Int32Array(bytes(b64));

// A mask string ("0010...") as booleans.
export const mask = (s) => Array.from(s || '', (c) => c === '1');

export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

// Series colours: distinguishable, the same joint the same colour in every plot.
export const palette = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f',
  '#bcbd22', '#17becf'];
