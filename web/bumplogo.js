// The page of one sample (docs/DESIGN.md section 8). The sample itself is the C program built with
// Emscripten; this script turns the query into its command line, builds the pass stepper, the
// method selector and the options from what the program describes (bl_web_describe), and shows
// what it reports each moment (bl_web_state). It computes nothing of the technique.
'use strict';

(function () {
  const $ = (id) => document.getElementById(id);
  const sample = document.body.dataset.sample;
  let errorLines = [];
  let described = null;
  let finished = false;

  // ?time=1.7&eye=1,2,3&hud&dump: each key a long option without its dashes, a bare key a flag.
  // dump: the requested frame, headless (at --time, --frames of them), as a PNG data URL in #frame.
  // A key with a value is one argument, --key=value, so that the native parser refuses a value given
  // to a flag (?hud=1) as it does on the command line; a NUL would cut the value short on its way to
  // C, so it is refused here, in the native style of one line.
  // A page writes no files: what the native program writes (--out, --step, a bench's JSON) it
  // refuses in one line, naming what to do instead.
  const writes = { out: 'the frame is on the canvas: the browser saves it (right click, "Save image as")',
    step: "the stepper shows each pass and its term here; the native program's --step DIR writes them",
    'bench-json': 'a page has no bench (no timer queries); the native program writes it',
    'bench-csv': 'a page has no bench (no timer queries); the native program writes it' };
  // What the native program measures or reads from disk, a page cannot: refused the same way.
  const nativeOnly = { bench: 'a page has no bench (no timer queries): the native program\'s --bench times it',
    compare: 'a page reads no files: the native program\'s --compare REF measures against an image' };
  function commandLine(search) {
    const args = [];
    let dump = false, error = null;
    for (const [key, value] of new URLSearchParams(search)) {
      if (error) break;
      if (key.includes('\0') || value.includes('\0'))
        error = sample + ': --' + key.replace(/\0/g, '\\0') + ': a NUL character in the query';
      else if (writes[key])
        error = `${sample}: ?${key}: a page writes no files: ${writes[key]}`;
      else if (nativeOnly[key])
        error = `${sample}: ?${key}: ${nativeOnly[key]}`;
      else if (key === 'dump' && value !== '')
        error = sample + ': dump takes no value';
      else if (key === 'dump')
        dump = true;
      else
        args.push(value === '' ? '--' + key : '--' + key + '=' + value);
    }
    if (dump) args.push('--headless', '--out', '/frame.png');
    return { args, dump, error };
  }
  const cli = commandLine(location.search);

  function log(line) {
    const el = $('log');
    el.textContent += line + '\n';
    el.scrollTop = el.scrollHeight;
  }

  // The native program's line, in the page's words: an option is a query key here, and its list
  // is on the page, not behind --help.
  function inPageWords(line) {
    const unknown = line.match(/unknown option '--([^']*)' \((?:did you mean --([^?]*)\? )?see --help\)/);
    if (!unknown) return { text: line, options: false };
    const hint = unknown[2] ? `did you mean ${unknown[2]}? ` : '';
    return { text: `${sample}: unknown query key '${unknown[1]}' (${hint}every key this page takes is listed below)`,
             options: true };
  }

  function showOptionList() {
    // The program printed its --help after an unknown key (web.c's page only): the list of keys.
    const list = $('option-list');
    list.querySelector('pre').textContent = $('log').textContent;
    list.hidden = false;
    list.open = true;
  }

  function showFailure() {
    // The program's own last line, as the native program prints it on stderr, once; nothing that
    // cannot work stays on the page (the controls act on a run there is not), the tutorial does.
    const said = inPageWords(errorLines.length ? errorLines[errorLines.length - 1] : sample + ': failed');
    $('error').textContent = said.text;
    $('stage').hidden = true;
    $('panel').hidden = true;
    if (said.options && !cli.dump) showOptionList();
  }

  function toDataUrl(bytes) {
    let binary = '';
    for (let i = 0; i < bytes.length; i += 0x8000)
      binary += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    return 'data:image/png;base64,' + btoa(binary);
  }

  function finish(status) {
    if (finished) return;
    finished = true;
    clearInterval(Module.blTimer);
    if (status !== 0) { showFailure(); return; }
    if (cli.dump) {
      let bytes;
      try {
        // The program gives a new file the mode the umask leaves, and Emscripten's umask leaves none.
        Module.FS.chmod('/frame.png', 0o644);
        bytes = Module.FS.readFile('/frame.png');
      } catch (e) {
        errorLines.push(sample + ': the dumped frame cannot be read back (' + (e.errno || e) + ')');
        showFailure();
        return;
      }
      const frame = $('frame');
      frame.textContent = toDataUrl(bytes);
      frame.dataset.done = '1';
    }
  }

  // An action's error (a refused option value) belongs to that action: shown beside the controls
  // until the next action, which clears it (and shows its own, if it fails too).
  const action = () => { $('action-error').textContent = ''; };
  const set = (what, value) => { action(); Module.ccall('bl_web_set', null, ['string', 'string'], [what, value]); };
  const key = (k) => { action(); Module.ccall('bl_web_key', null, ['number'], [k.charCodeAt(0)]); };
  // A checkbox the learner just changed shows what they asked until the program has taken its key,
  // at its next frame (a software rasteriser may take a second to get there): a state poll in
  // between would set it back for that while. After 5 s without it, the program's word stands.
  const asked = {};
  const toggle = (id, k) => {
    $(id).onchange = () => { asked[id] = { checked: $(id).checked, at: performance.now() }; key(k); };
  };
  const showChecked = (id, value) => {
    const a = asked[id];
    if (a && a.checked !== value && performance.now() - a.at < 5000) return;
    delete asked[id];
    $(id).checked = value;
  };

  function buildPage(d) {
    const methods = $('method');
    d.methods.forEach((m, i) => {
      const o = document.createElement('option');
      o.value = i;
      o.textContent = m.name + (m.reference ? ' (reference)' : '') + (m.float && !d.float_targets ? ' (needs float targets: not in this browser)' : '');
      methods.appendChild(o);
    });
    methods.onchange = () => set('method', methods.value);
    $('prev').onclick = () => key('[');
    $('next').onclick = () => key(']');
    $('all').onclick = () => key('0');
    // The clock: play or pause (the window's Space), and a moment chosen on the slider, held there.
    $('play').onclick = () => key(' ');
    $('time').oninput = () => set('time', $('time').value);
    toggle('term', 'T');
    const samples = $('samples');
    for (let n = 1; n <= 8 && n <= d.max_samples; n *= 2) {
      const o = document.createElement('option');
      o.value = n;
      o.textContent = n;
      samples.appendChild(o);
    }
    samples.onchange = () => set('samples', samples.value);
    // A pass's blend tried in its place, from GL's own lists, and back to the technique's own.
    [['blend-equation', d.blend_equations], ['blend-src', d.blend_factors], ['blend-dst', d.blend_factors]]
      .forEach(([id, names]) => names.forEach((n) => {
        const o = document.createElement('option'); o.textContent = n; $(id).appendChild(o);
      }));
    const tryBlend = () => {
      const pass = shownPass();
      if (pass) set('blend', `${pass}=${$('blend-equation').value}:${$('blend-src').value}:${$('blend-dst').value}`);
    };
    ['blend-equation', 'blend-src', 'blend-dst'].forEach((id) => { $(id).onchange = tryBlend; });
    $('blend-own').onclick = () => { const pass = shownPass(); if (pass) set('blend', pass + '='); };
    // The tutorial's commands: each sets the live frame to what it shows, without a reload.
    document.querySelectorAll('a.live').forEach((a) => {
      a.onclick = (e) => {
        e.preventDefault();
        document.querySelectorAll('a.live.shown').forEach((x) => x.classList.remove('shown'));
        a.classList.add('shown');
        set('command', a.dataset.args);
      };
    });
    toggle('truth', 'D');
    // The sample's own keys on the canvas, in the words of its --help (07: R auto).
    $('sample-keys').textContent = d.keys ? 'its keys on the frame: ' + d.keys : '';
    $('sample-keys').hidden = !d.keys;
    const form = $('options');
    d.options.forEach((o, i) => {
      const label = document.createElement('label');
      let input;
      if (o.type === 'choice') {
        input = document.createElement('select');
        o.choices.forEach((c) => { const e = document.createElement('option'); e.textContent = c; input.appendChild(e); });
      } else {
        input = document.createElement('input');
        if (o.type === 'flag') input.type = 'checkbox';
        else if (o.type === 'int' || o.type === 'float') {
          input.type = 'number';
          input.min = o.min; input.max = o.max;
          input.step = o.type === 'int' ? 1 : 'any';
        } else input.type = 'text';
      }
      input.id = 'option' + o.name.replace(/^--/, '-');
      input.dataset.type = o.type;
      const settable = o.live;
      input.disabled = !settable;
      input.onchange = () => set('option', o.name + ' ' + (o.type === 'flag' ? (input.checked ? '1' : '0') : input.value));
      const range = o.type === 'int' || o.type === 'float' ? ` in [${o.min}, ${o.max}]` : '';
      label.append(o.name + ' ', input);
      const help = document.createElement('span');
      help.className = 'help';
      help.textContent = o.help + range + (settable ? '' : ' (in the query only: ?' + o.name.slice(2) + '=...)');
      label.appendChild(help);
      form.appendChild(label);
    });
    form.onsubmit = (e) => e.preventDefault();
    if (sample === '08_flybox') {
      // A page has no serial port: the emulator runs in the page, and the browser reads gamepads.
      const fly = (q, text) => { const a = document.createElement('a'); a.href = '?' + q; a.textContent = text; return a; };
      $('note').append('The browser has no serial port for a real Flybox. Fly the ',
        fly('flybox=sim', 'simulated box'), ' (the emulator, in the page, through the record format) or a ',
        fly('gamepad', 'gamepad'), ' (press one of its buttons first: a browser shows a gamepad only then).');
    }
    if (!d.float_targets)
      log('this browser has no EXT_color_buffer_float: the float methods cannot render here');
  }

  // The pixel's history as a table, the window's panel's columns: a row a line, tabs between cells
  // (the run's "table"); a line without a tab is a caption. Made again only when it changes.
  let shownTable = null;
  function showHistory(s) {
    const table = s.pixel ? s.table : '';
    if (table === shownTable) return;
    shownTable = table;
    const box = $('pixel');
    box.textContent = '';
    if (!table) return;
    const lines = table.split('\n').filter((l) => l !== '');
    const rows = lines.filter((l) => l.includes('\t')).map((l) => l.split('\t'));
    const captions = lines.filter((l) => !l.includes('\t'));
    const t = document.createElement('table');
    t.className = 'history';
    const caption = t.createCaption();
    caption.textContent = `${captions[0] || ''} (Esc on the canvas clears)`;
    rows.forEach((cells, r) => {
      const tr = (r === 0 ? t.createTHead() : t.tBodies[0] || t.createTBody()).insertRow();
      cells.forEach((c) => {
        const cell = document.createElement(r === 0 ? 'th' : 'td');
        cell.textContent = c;
        if (c === 'CLAMPED') cell.className = 'clamped';
        tr.appendChild(cell);
      });
    });
    box.appendChild(t);
    captions.slice(1).forEach((c) => {
      const p = document.createElement('p');
      p.className = 'history-note';
      p.textContent = c;
      box.appendChild(p);
    });
  }

  // A Flybox's or gamepad's state as gauges (SVG): the stick's x and y as a dot in a square, its
  // twist as a bar, the two levers as bars from their rest end (-1), the buttons as lamps.
  function showInput(input) {
    $('gauges').hidden = false;
    const bar = (id, v) => { const r = $(id); r.setAttribute('width', (46 * (v + 1)).toFixed(1)); };
    $('stick').setAttribute('cx', (50 + 44 * input.x).toFixed(1));
    $('stick').setAttribute('cy', (50 - 44 * input.y).toFixed(1));
    bar('twist', input.twist);
    bar('lever1', input.lever1);
    bar('lever2', input.lever2);
    for (let b = 0; b < 8; b++)
      $('button' + b).setAttribute('fill', input.buttons & (1 << b) ? '#ffd84d' : '#3a3b40');
    $('gauges-state').textContent = input.connected ? '' : '(not connected: at rest)';
  }

  let lastState = null;
  // The name of the pass the frame stops at (null: all of them).
  function shownPass() {
    const s = lastState;
    if (!s || !described || s.stop < 0) return null;
    const m = described.methods[s.method];
    return s.stop < m.passes.length ? m.passes[s.stop].name : null;
  }

  function showState() {
    const s = JSON.parse(Module.UTF8ToString(Module._bl_web_state()));
    if (!s || !described) return;
    lastState = s;
    const m = described.methods[s.method];
    const methods = $('method');
    if (document.activeElement !== methods) methods.value = s.method;
    $('method-summary').textContent = m.summary;
    if (s.stop >= 0 && s.stop < m.passes.length) {
      const p = m.passes[s.stop];
      $('pass-name').textContent = `pass ${s.stop + 1}/${m.passes.length}: ${p.name}`;
      $('pass-summary').textContent = p.summary;
      $('blend').textContent = 'blend: ' + s.blend.replace(/\n/g, ' ') + (s.mixed ? ' (and others)' : '') +
        (s.blend_changed ? ' (tried in its place)' : '');
      $('blend-fields').hidden = false;
      [['blend-equation', s.blend_equation], ['blend-src', s.blend_src], ['blend-dst', s.blend_dst]].forEach(([id, v]) => {
        if (document.activeElement !== $(id)) $(id).value = v;
      });
      $('blend-own').hidden = !s.blend_changed;
    } else {
      $('blend-fields').hidden = true;
      $('pass-name').textContent = m.passes.length > 1 ? `all ${m.passes.length} passes` : `its only pass: ${m.passes[0].name}`;
      $('pass-summary').textContent = '';
      $('blend').textContent = '';
    }
    showChecked('term', s.term);
    $('play').textContent = s.paused ? '\u25B6 play' : '\u275A\u275A pause';
    $('play').setAttribute('aria-pressed', s.paused ? 'false' : 'true');
    const time = $('time');
    time.max = Math.max(60, Math.ceil(s.time));
    if (document.activeElement !== time) time.value = s.time;
    $('time-value').textContent = s.time.toFixed(2) + ' s';
    if (document.activeElement !== $('samples')) $('samples').value = s.samples;
    showChecked('truth', s.truth);
    $('truth-status').textContent = s.truth_status;
    // One frame's start to the next. Under a virtual time budget (headless screenshots) the browser's
    // clock stands still while a frame works, and no clock in a page reads real time: say so.
    $('frame-ms').textContent = s.frame_ms > 0 ? s.frame_ms.toFixed(2) : '- (the clock stood still: virtual time?)';
    // The sample's HUD line, or the input's warning; with a Flybox or gamepad drawn as gauges, the
    // sample's text of them (08's bars) goes under the gauges, as the HUD has it.
    // A state of several lines (08's gauges as text, its keys) is shown as lines, not run on.
    const lines = !!(s.status && !s.input && s.status.includes('\n'));
    $('status').textContent = s.status && !s.input && !lines ? ' \u00b7 ' + s.status : '';
    $('status-lines').textContent = lines ? s.status : '';
    if (s.input) $('gauges-text').textContent = s.status;
    described.options.forEach((o, i) => {
      const input = $('option' + o.name.replace(/^--/, '-'));
      if (!input || document.activeElement === input || s.options[i] === null) return;
      if (o.type === 'flag') input.checked = s.options[i]; else input.value = s.options[i];
    });
    showHistory(s);
    if (s.input) showInput(s.input);
    // The clicked pixel stays marked, as in the window, over the canvas at its displayed scale.
    const marker = $('marker'), canvas = $('canvas');
    marker.hidden = !s.pixel;
    if (s.pixel) {
      marker.style.left = ((s.pixel[0] + 0.5) * canvas.clientWidth / canvas.width) + 'px';
      marker.style.top = ((s.pixel[1] + 0.5) * canvas.clientHeight / canvas.height) + 'px';
    }
  }

  window.Module = {
    canvas: $('canvas'),
    // Before the frames: what the program prints (--help, --list-methods) is the page's log. While
    // they run, a pixel's history is the table (not its text again), and an error is the action's.
    print: (line) => { if (!Module.blRunning) log(line); },
    printErr: (line) => {
      errorLines.push(line);
      if (Module.blRunning && !finished) $('action-error').textContent = line;
      else if (!Module.blRunning) log(line);
    },
    onRuntimeInitialized: () => {
      if (cli.error) { errorLines.push(cli.error); finish(2); return; }
      const status = Module.callMain(cli.args);
      if (typeof status === 'number' && !Module.blRunning) finish(status);
    },
    onExit: (status) => finish(status),
    blStarted: () => {
      Module.blRunning = true;
      described = JSON.parse(Module.UTF8ToString(Module._bl_web_describe()));
      buildPage(described);
      if (!cli.dump) Module.blTimer = setInterval(showState, 200);
    },
    blFinished: (status) => finish(status),
  };
})();
