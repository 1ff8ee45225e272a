// Drives Debian's chromium (headless, SwiftShader's WebGL 2) through the sample pages with
// playwright-core, and writes what each page showed, for tests/web/web_test.py to judge.
//   node page_driver.js PLAYWRIGHT_DIR BASE_URL OUT_DIR CASE...
// A case is NAME=QUERY for a page's dump (writes NAME.png, or NAME.error with the text of #error),
// or NAME=!N!QUERY for the interactive page: it steps to pass N with the stepper's next, switches to
// the term view, clicks the canvas's middle and writes NAME.json with what the page showed then.
'use strict';
const fs = require('fs');
const path = require('path');

async function main() {
  const [playwrightDir, base, outDir, ...cases] = process.argv.slice(2);
  const { chromium } = require(path.join(playwrightDir, 'playwright-core'));
  const browser = await chromium.launch({
    executablePath: process.env.BL_CHROMIUM || '/usr/bin/chromium',
    args: ['--headless=new', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox',
      '--ignore-gpu-blocklist'],
  });
  let failures = 0;
  try {
    for (const c of cases) {
      const eq = c.indexOf('=');
      const name = c.slice(0, eq);
      let query = c.slice(eq + 1);
      const interactive = query.startsWith('!');
      let steps = 0;
      if (interactive) {
        steps = parseInt(query.slice(1), 10);
        query = query.slice(query.indexOf('!', 1) + 1);
      }
      const page = await browser.newPage();
      const errors = [];
      page.on('pageerror', (e) => errors.push(String(e)));
      try {
        await page.goto(`${base}?${query}`);
        if (interactive) {
          await page.waitForFunction(() => document.getElementById('method').options.length > 0, null, { timeout: 60000 });
          for (let k = 0; k < steps; k++) await page.click('#next');
          await page.waitForFunction((n) => document.getElementById('pass-name').textContent.startsWith(`pass ${n}/`),
                                     steps, { timeout: 20000 });
          await page.check('#term');
          const box = await page.locator('#canvas').boundingBox();
          await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
          await page.waitForFunction(() => document.getElementById('pixel').textContent !== '', null, { timeout: 20000 });
          await page.waitForTimeout(400); // one more state poll: the term checkbox as the program has it
          // The first numeric option: its largest value is taken, one past it refused in one line.
          const option = await page.evaluate(() => {
            const i = document.querySelector('#options input[type=number]');
            return i ? { id: '#' + i.id, max: i.max } : null;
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
              document.getElementById(a.id).value === a.max && document.getElementById('log').textContent.includes('expected'));
            changed = { max: option.max, taken, refused, log: await page.textContent('#log') };
          }
          const shown = await page.evaluate(() => ({
            pass: document.getElementById('pass-name').textContent,
            summary: document.getElementById('pass-summary').textContent,
            blend: document.getElementById('blend').textContent,
            term: document.getElementById('term').checked,
            pixel: document.getElementById('pixel').textContent,
            options: document.getElementById('options').querySelectorAll('label').length,
            methods: Array.from(document.getElementById('method').options).map((o) => o.textContent),
            frame_ms: document.getElementById('frame-ms').textContent,
            status: document.getElementById('status').textContent,
            error: document.getElementById('error').textContent,
          }));
          shown.option = changed;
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
