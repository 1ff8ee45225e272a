// A page's frame time, as the page shows it (#frame-ms: one frame's start to the next), read four
// times a second for a few seconds in Debian's headless chromium (SwiftShader's WebGL 2), the way
// tests/web/page_driver.js opens pages. A bench, not a test: it prints what it measured.
//   node tests/bench/page_frame_time.js [--seconds S] [--json FILE] SAMPLE [QUERY]
// e.g. node tests/bench/page_frame_time.js 99_full_scene size=1280x720
// It serves build-web/ itself, waits for the first frames, skips a second of warm-up, and prints
// the median, p5 and p95 of what it read, with the count. Exit 2 for bad usage, 1 when the page
// fails (its #error) or shows no frame time.
'use strict';
const fs = require('fs');
const http = require('http');
const path = require('path');

const root = path.resolve(__dirname, '..', '..');
const web = path.join(root, 'build-web');

function usage(why) {
  console.error(`page_frame_time: ${why} (usage: node tests/bench/page_frame_time.js [--seconds S] [--json FILE] SAMPLE [QUERY])`);
  process.exit(2);
}

function parse(argv) {
  const o = { seconds: 5, json: null, sample: null, query: '' };
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--seconds') {
      o.seconds = Number(argv[++i]);
      if (!(o.seconds > 0 && o.seconds <= 600)) usage(`--seconds: expected a number in (0, 600], got '${argv[i]}'`);
    } else if (argv[i] === '--json') {
      o.json = argv[++i];
      if (!o.json) usage('--json takes a file');
    } else if (!o.sample) {
      o.sample = argv[i];
    } else if (!o.query) {
      o.query = argv[i];
    } else {
      usage(`one sample and one query, not '${argv[i]}'`);
    }
  }
  if (!o.sample || !/^\d\d_\w+$/.test(o.sample)) usage(`no sample named NN_name: '${o.sample || ''}'`);
  if (!fs.existsSync(path.join(web, o.sample + '.html'))) usage(`no page ${o.sample}.html in build-web/ (scripts/quickstart.sh web builds it)`);
  return o;
}

function serve() {
  const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm', '.css': 'text/css',
                  '.data': 'application/octet-stream', '.png': 'image/png', '.svg': 'image/svg+xml' };
  const server = http.createServer((req, res) => {
    const file = path.join(web, decodeURIComponent(new URL(req.url, 'http://x').pathname));
    if (!file.startsWith(web) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
      res.writeHead(404);
      res.end();
      return;
    }
    res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
    fs.createReadStream(file).pipe(res);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

function percentile(sorted, p) {
  return sorted[Math.min(sorted.length - 1, Math.max(0, Math.round((p / 100) * (sorted.length - 1))))];
}

async function main() {
  const o = parse(process.argv.slice(2));
  const server = await serve();
  const browser = await require(path.join(root, 'tests', 'web', 'chromium.js')).launch(path.join(root, 'web', 'node_modules'));
  let status = 0;
  try {
    const page = await browser.newPage({ viewport: { width: 1600, height: 1000 } });
    await page.goto(`http://127.0.0.1:${server.address().port}/${o.sample}.html?${o.query}`);
    await page.waitForFunction(() => document.getElementById('error').textContent !== '' ||
                               /^\d/.test(document.getElementById('frame-ms').textContent), null, { timeout: 120000 });
    const error = await page.textContent('#error');
    if (error) throw new Error(error);
    await page.waitForTimeout(1000); // warm-up: the first frames compile shaders
    const read = [];
    const until = Date.now() + 1000 * o.seconds;
    while (Date.now() < until) {
      const v = parseFloat(await page.textContent('#frame-ms'));
      if (v > 0) read.push(v);
      await page.waitForTimeout(250);
    }
    if (!read.length) throw new Error('the page showed no frame time');
    const sorted = read.slice().sort((a, b) => a - b);
    const result = { sample: o.sample, query: o.query, seconds: o.seconds, reads: read.length,
                     median: percentile(sorted, 50), p5: percentile(sorted, 5), p95: percentile(sorted, 95),
                     browser: `chromium ${browser.version()}, SwiftShader` };
    console.log(`${o.sample}?${o.query}: frame ${result.median.toFixed(1)} ms median (p5 ${result.p5.toFixed(1)}, ` +
                `p95 ${result.p95.toFixed(1)}), ${read.length} reads over ${o.seconds} s, ${result.browser}`);
    if (o.json) fs.writeFileSync(o.json, JSON.stringify(result, null, 1) + '\n');
  } catch (e) {
    console.error(`page_frame_time: ${o.sample}: ${String(e.message || e).split('\n')[0]}`);
    status = 1;
  } finally {
    await browser.close();
    server.close();
  }
  process.exit(status);
}

main();
