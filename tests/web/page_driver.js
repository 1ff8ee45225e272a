// Drives a browser through the sample pages with playwright-core, and writes what each page showed,
// for tests/web/web_test.py to judge: Debian's chromium (headless, SwiftShader's WebGL 2), or with
// BL_BROWSER=firefox Debian's Firefox ESR (WebGL 2 on llvmpipe, in a real window: run under Xvfb).
//   node page_driver.js PLAYWRIGHT_DIR BASE_URL OUT_DIR CASE...
// A case is NAME=QUERY for a page's dump (writes NAME.png, or NAME.error with the text of #error),
// or NAME=!N!QUERY for the interactive page: it steps to pass N with the stepper's next, switches to
// the term view, clicks the canvas's middle and writes NAME.json with what the page showed then; or
// NAME=?QUERY for an interactive page whose query is refused: NAME.refused.json, what it shows; or
// NAME=@QUERY for a page given ?pixel=X,Y: NAME.pixel.json, the history it shows without a click.
'use strict';
const fs = require('fs');
const path = require('path');

async function main() {
  const [playwrightDir, base, outDir, ...cases] = process.argv.slice(2);
  const browser = await require(process.env.BL_BROWSER === 'firefox' ? './firefox.js' : './chromium.js')
    .launch(playwrightDir);
  let failures = 0;
  try {
    for (const c of cases) {
      const eq = c.indexOf('=');
      const name = c.slice(0, eq);
      let query = c.slice(eq + 1);
      const interactive = query.startsWith('!');
      const refused = query.startsWith('?'); // an interactive page whose query fails: what it shows
      if (refused) query = query.slice(1);
      const asked = query.startsWith('@'); // a page given ?pixel=: the history it shows unclicked
      if (asked) query = query.slice(1);
      let steps = 0;
      if (interactive) {
        steps = parseInt(query.slice(1), 10);
        query = query.slice(query.indexOf('!', 1) + 1);
      }
      const page = await browser.newPage();
      const errors = [], consoleErrors = [];
      page.on('pageerror', (e) => errors.push(String(e)));
      // The console's errors and warnings of WebGL (an invalid readPixels format at a click).
      page.on('console', (m) => {
        if (m.type() === 'error' || (m.type() === 'warning' && /WebGL|GL_INVALID|INVALID_/.test(m.text())))
          consoleErrors.push(m.text());
      });
      try {
        await page.goto(`${base}?${query}`);
        if (asked) {
          await page.waitForFunction(() => document.querySelector('#pixel table') !== null, null, { timeout: 60000 })
            .catch(() => {});
          const shown = await page.evaluate(() => {
            const t = document.querySelector('#pixel table');
            return { caption: t && t.caption ? t.caption.textContent : null, rows: t && t.tBodies[0] ? t.tBodies[0].rows.length : 0,
                     marker: !document.getElementById('marker').hidden, error: document.getElementById('error').textContent };
          });
          fs.writeFileSync(path.join(outDir, name + '.pixel.json'), JSON.stringify(shown, null, 1));
        } else if (refused) {
          await page.waitForFunction(() => document.getElementById('error').textContent !== '', null, { timeout: 60000 });
          const shown = await page.evaluate(() => {
            const error = document.getElementById('error').textContent;
            const visible = (id) => { const e = document.getElementById(id); return !!(e && e.offsetParent !== null); };
            const list = document.getElementById('option-list');
            return { error, times: document.body.innerText.split(error).length - 1, panel: visible('panel'),
                     canvas: visible('canvas'), tutorial: !!document.querySelector('article.readme h1') && document.querySelector('article.readme').offsetParent !== null,
                     // The page's own keys (its query's form), not the native --help's options.
                     options_listed: !!(list && !list.hidden && list.textContent.includes("page takes these keys") &&
                                        list.textContent.includes('  method=NAME') && !list.textContent.includes('--out')),
                     buttons: Array.from(document.querySelectorAll('#live button, #live select, #live input'))
                       .filter((b) => b.offsetParent !== null && !b.disabled).length };
          });
          fs.writeFileSync(path.join(outDir, name + '.refused.json'), JSON.stringify(shown, null, 1));
        } else if (interactive) {
          await page.waitForFunction(() => document.getElementById('method').options.length > 0, null, { timeout: 60000 });
          for (let k = 0; k < steps; k++) await page.click('#next');
          if (steps > 0)
            await page.waitForFunction((n) => document.getElementById('pass-name').textContent.startsWith(`pass ${n}/`),
                                       steps, { timeout: 20000 });
          // Another blend for the stopped pass, from GL's list, then the technique's own again.
          let blendTried = null;
          if (steps > 0 && await page.isVisible('#blend-fields')) {
            const own = await page.textContent('#blend');
            const equation = await page.inputValue('#blend-equation');
            const other = equation === 'max' ? 'min' : 'max';
            await page.selectOption('#blend-equation', other);
            await page.waitForFunction((o) => document.getElementById('blend').textContent.includes(o), other,
                                       { timeout: 30000 }).catch(() => {});
            const tried = await page.textContent('#blend');
            const ownButton = await page.isVisible('#blend-own');
            if (ownButton) await page.click('#blend-own');
            await page.waitForFunction((t) => document.getElementById('blend').textContent === t, own,
                                       { timeout: 30000 }).catch(() => {});
            blendTried = { own, other, tried, own_button: ownButton, back: await page.textContent('#blend') };
          }
          // The clock: pause and play again, then a moment on the slider, held there.
          const clock = { first: await page.textContent('#play') };
          await page.click('#play');
          await page.waitForFunction((t) => document.getElementById('play').textContent !== t, clock.first,
                                     { timeout: 20000 }).catch(() => {});
          clock.clicked = await page.textContent('#play');
          await page.click('#play');
          await page.waitForFunction((t) => document.getElementById('play').textContent === t, clock.first,
                                     { timeout: 20000 }).catch(() => {});
          clock.again = await page.textContent('#play');
          await page.locator('#time').fill('2.5');
          await page.waitForFunction(() => document.getElementById('time-value').textContent === '2.50 s', null,
                                     { timeout: 20000 }).catch(() => {});
          await page.waitForTimeout(500);
          clock.held = await page.textContent('#time-value');
          clock.held_play = await page.textContent('#play');
          // Every option a page can take is a live field (07's --dvr too); a file list (06's
          // --slices) is the query's only: the page reads only what the build preloaded.
          clock.options_disabled = await page.evaluate(() =>
            Array.from(document.querySelectorAll('#options input, #options select'))
              .filter((i) => i.disabled && i.dataset.type !== 'paths').map((i) => i.id));
          // 07's lesson, the resize factor, changed live: the sample is made again with it.
          if (await page.$('#option-dvr')) {
            await page.fill('#option-dvr', '0.25');
            await page.press('#option-dvr', 'Tab');
            await page.waitForFunction(() => document.getElementById('status').textContent.includes('F 0.250'), null,
                                       { timeout: 30000 }).catch(() => {});
            clock.dvr = { status: await page.textContent('#status'), field: await page.inputValue('#option-dvr') };
          }
          await page.check('#term');
          const box = await page.locator('#canvas').boundingBox();
          const before = consoleErrors.length;
          await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
          await page.waitForFunction(() => document.querySelector('#pixel table') !== null, null, { timeout: 20000 });
          await page.waitForTimeout(300);
          const clickErrors = consoleErrors.slice(before);
          await page.waitForTimeout(400); // one more state poll: the term checkbox as the program has it
          // The first numeric option: its largest value is taken, one past it refused in one line.
          const option = await page.evaluate(() => {
            const i = document.querySelector('#options input[type=number]');
            return i ? { id: '#' + i.id, max: i.max, min: i.min } : null;
          });
          let changed = null;
          if (option) {
            // The page's state poll runs between frames, and a frame at an option's largest value
            // can take seconds in a software rasteriser: wait for what the field should come to
            // show (at most 60 s), then read what it shows.
            const set = async (v, settled) => {
              await page.fill(option.id, v);
              await page.press(option.id, 'Tab'); // a change event, and the field no longer focused
              await page.waitForFunction(settled, { id: option.id.slice(1), max: option.max },
                                         { timeout: 60000 }).catch(() => {});
              return page.inputValue(option.id);
            };
            const taken = await set(String(option.max), (a) => document.getElementById(a.id).value === a.max);
            const refused = await set(String(Number(option.max) + 1), (a) =>
              document.getElementById(a.id).value === a.max &&
              document.getElementById('action-error').textContent.includes('expected'));
            const refusal = await page.textContent('#action-error');
            // The next action that succeeds clears the refusal: the smallest value (the field shows
            // the largest again, so giving that would change nothing and be no action).
            await page.fill(option.id, String(option.min));
            await page.press(option.id, 'Tab');
            await page.waitForFunction(() => document.getElementById('action-error').textContent === '', null,
                                       { timeout: 60000 }).catch(() => {});
            changed = { max: option.max, taken, refused, refusal, after: await page.textContent('#action-error'),
                        log: await page.textContent('#log') };
          }
          // The difference from the truth: on, until its truth is whole and its PSNR shown; then the
          // samples a pixel the page offers, one picked.
          await page.check('#truth');
          await page.waitForFunction(() => document.getElementById('truth-status').textContent.includes('PSNR'), null,
                                     { timeout: 120000 }).catch(() => {});
          const truth = await page.textContent('#truth-status');
          const samplesOffered = await page.evaluate(() =>
            Array.from(document.getElementById('samples').options).map((o) => Number(o.value)));
          let samplesTaken = null;
          if (samplesOffered.includes(4)) {
            await page.selectOption('#samples', '4');
            await page.waitForFunction(() => /4 sample/.test(document.getElementById('truth-status').textContent) ||
                                       document.getElementById('samples').value === '4', null,
                                       { timeout: 60000 }).catch(() => {});
            samplesTaken = await page.inputValue('#samples');
          }
          await page.uncheck('#truth');
          const shown = await page.evaluate(() => ({
            pass: document.getElementById('pass-name').textContent,
            summary: document.getElementById('pass-summary').textContent,
            blend: document.getElementById('blend').textContent,
            term: document.getElementById('term').checked,
            pixel: (() => { // the history's table: its caption, header and rows
              const t = document.querySelector('#pixel table');
              return t ? { caption: t.caption ? t.caption.textContent : '',
                           header: Array.from(t.tHead.rows[0].cells).map((c) => c.textContent),
                           rows: t.tBodies[0] ? t.tBodies[0].rows.length : 0 } : null;
            })(),
            log: document.getElementById('log').textContent,
            gauges: document.getElementById('gauges').offsetParent !== null, // a Flybox's or gamepad's, drawn
            stick: document.getElementById('stick').getAttribute('cx'),
            options: document.getElementById('options').querySelectorAll('label').length,
            methods: Array.from(document.getElementById('method').options).map((o) => o.textContent),
            frame_ms: document.getElementById('frame-ms').textContent,
            status: document.getElementById('status').textContent,
            status_lines: document.getElementById('status-lines').textContent,
            sample_keys: document.getElementById('sample-keys').textContent,
            error: document.getElementById('error').textContent,
          }));
          // A live link of the tutorial's: the first that sets another method, clicked.
          let live = null;
          const link = await page.evaluate(() => {
            const current = document.getElementById('method').selectedOptions[0].textContent.split(' ')[0];
            const links = Array.from(document.querySelectorAll('article a.live'));
            const a = links.find((l) => /--method (\S+)/.test(l.dataset.args) &&
                                        l.dataset.args.match(/--method (\S+)/)[1] !== current);
            if (!a) return { count: links.length };
            a.id = 'live-under-test';
            return { count: links.length, args: a.dataset.args, method: a.dataset.args.match(/--method (\S+)/)[1] };
          });
          if (link.method) {
            await page.click('#live-under-test');
            await page.waitForFunction((m) => document.getElementById('method').selectedOptions[0].textContent.startsWith(m),
                                       link.method, { timeout: 30000 }).catch(() => {});
            link.shown = await page.evaluate(() => document.getElementById('method').selectedOptions[0].textContent);
            link.url = page.url();
          }
          live = link;
          shown.option = changed;
          shown.clock = clock;
          shown.blend_tried = blendTried;
          shown.click_errors = clickErrors;
          shown.console_errors = consoleErrors;
          shown.live = live;
          shown.truth = truth;
          shown.samples_offered = samplesOffered;
          shown.samples_taken = samplesTaken;
          // The page at a phone's width and a desktop's: how wide it is, and what runs past its edge.
          shown.widths = {};
          for (const width of [390, 1440]) {
            await page.setViewportSize({ width, height: 844 });
            await page.waitForTimeout(300);
            shown.widths[width] = await page.evaluate(() => {
              const w = document.documentElement.clientWidth;
              const past = Array.from(document.querySelectorAll('body *'))
                .filter((e) => e.children.length === 0 && e.getBoundingClientRect().right > w + 1 &&
                        !e.closest('pre, table, #pixel'))
                .slice(0, 3).map((e) => `${e.tagName.toLowerCase()} ${e.textContent.slice(0, 40)}`);
              return { client: w, scroll: document.documentElement.scrollWidth, past };
            });
          }
          fs.writeFileSync(path.join(outDir, name + '.json'), JSON.stringify(shown, null, 1));
        } else {
          await page.waitForFunction(() => document.getElementById('error').textContent !== '' ||
                                            document.getElementById('frame').dataset.done === '1', null, { timeout: 90000 });
          const error = await page.textContent('#error');
          const frame = await page.textContent('#frame');
          if (error) fs.writeFileSync(path.join(outDir, name + '.error'), error);
          else fs.writeFileSync(path.join(outDir, name + '.png'), Buffer.from(frame.split(',')[1], 'base64'));
          fs.writeFileSync(path.join(outDir, name + '.frame'), frame.slice(0, 22));
        }
      } catch (e) {
        failures++;
        fs.writeFileSync(path.join(outDir, name + '.failed'), `${e}\n${errors.join('\n')}\n` +
          (await page.textContent('#log').catch(() => '')));
      }
      await page.close();
    }
  } finally {
    await browser.close();
  }
  process.exit(failures ? 1 : 0);
}

main().catch((e) => { console.error(`page_driver: ${e}`); process.exit(2); });
