// Opens the lab page in headless Chromium in REAL time (the browser tests use virtual time,
// under which performance.now() stands still) and prints what the page measured: the frame
// times (?measure_frames=N: each animation frame's work in ms and the interval between
// frames) or the seconds per step (?step_seconds=A,B). Talks to Chromium over
// --remote-debugging-pipe (the DevTools protocol, NUL-separated JSON on fds 3 and 4), so it
// needs nothing beyond node. docs/performance.md gives the commands and the numbers.
//   node benchmarks/lab_page_timing.js 'file:///abs/lab.html?...' ELEMENT_ID [SECONDS]
'use strict';
const { spawn } = require('child_process');
const os = require('os');
const fs = require('fs');
const path = require('path');

const [url, element, seconds = '120'] = process.argv.slice(2);
if (!url || !element) {
  console.error('usage: node lab_page_timing.js URL ELEMENT_ID [SECONDS]');
  process.exit(2);
}
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'lab-timing-'));
const chrome = spawn('/usr/bin/chromium', ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--window-size=1280,1000',
  '--user-data-dir=' + profile, '--remote-debugging-pipe', 'about:blank'],
  { stdio: ['ignore', 'ignore', 'ignore', 'pipe', 'pipe'] });
const toChrome = chrome.stdio[3], fromChrome = chrome.stdio[4];
let id = 0, buffer = '';
const waiting = new Map();
function send(method, params = {}, sessionId) {
  const message = { id: ++id, method, params };
  if (sessionId) message.sessionId = sessionId;
  toChrome.write(JSON.stringify(message) + '\0');
  return new Promise((resolve) => waiting.set(message.id, resolve));
}
fromChrome.on('data', (chunk) => {
  buffer += chunk.toString();
  let end;
  while ((end = buffer.indexOf('\0')) >= 0) {
    const message = JSON.parse(buffer.slice(0, end));
    buffer = buffer.slice(end + 1);
    if (message.id && waiting.has(message.id)) waiting.get(message.id)(message);
  }
});
const finish = (code) => {  // the profile goes once Chromium has exited (it writes to it until then)
  chrome.on('exit', () => { fs.rmSync(profile, { recursive: true, force: true }); process.exit(code); });
  chrome.kill();
};
(async () => {
  const target = await send('Target.createTarget', { url });
  const attached = await send('Target.attachToTarget', { targetId: target.result.targetId, flatten: true });
  const session = attached.result.sessionId;
  const deadline = Date.now() + Number(seconds) * 1000;
  while (Date.now() < deadline) {
    const r = await send('Runtime.evaluate', { expression:
      `(() => { const e = document.getElementById(${JSON.stringify(element)}); return e && e.dataset.done ? e.textContent : ''; })()`,
      returnByValue: true }, session);
    const text = r.result && r.result.result ? r.result.result.value : '';
    if (text) { console.log(text); finish(0); return; }
    await new Promise((resolve) => setTimeout(resolve, 250));
  }
  console.error('lab_page_timing: #' + element + ' not written within ' + seconds + ' s');
  finish(1);
})();
