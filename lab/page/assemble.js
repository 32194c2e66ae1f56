// Assembles the lab page (cmake/wasm.cmake runs it): lab.html with lab.css, uPlot's script
// and style, the Emscripten module (wasm embedded) and lab.js inlined at their markers, so
// the page needs no other file and no network. Usage:
//   node assemble.js PAGE_DIR UPLOT_DIST MODULE_JS OUT_HTML
'use strict';
const fs = require('fs');
const path = require('path');
const [pageDir, uplotDir, moduleJs, out] = process.argv.slice(2);
const read = (f) => fs.readFileSync(f, 'utf8');
// Inside a <script>, "</script" would end it early; JS reads "<\/" as "</".
const script = (text) => text.replace(/<\/(script)/gi, '<\\/$1');
const parts = {
  '/*@LAB_CSS@*/': read(path.join(pageDir, 'lab.css')),
  '/*@UPLOT_CSS@*/': read(path.join(uplotDir, 'uPlot.min.css')),
  '/*@UPLOT_JS@*/': script(read(path.join(uplotDir, 'uPlot.iife.min.js'))),
  '/*@MODULE_JS@*/': script(read(moduleJs)),
  '/*@LAB_JS@*/': script(read(path.join(pageDir, 'lab.js'))),
};
let html = read(path.join(pageDir, 'lab.html'));
for (const [marker, text] of Object.entries(parts)) {
  if (!html.includes(marker)) throw new Error(`assemble: ${marker} missing from lab.html`);
  html = html.split(marker).join(text);  // split/join: no '$' patterns, unlike replace
}
const tmp = out + '.tmp';
fs.writeFileSync(tmp, html);
fs.renameSync(tmp, out);
