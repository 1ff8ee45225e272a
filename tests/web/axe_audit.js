// Deque's axe-core over the site's pages, in Debian's headless chromium (or Firefox ESR with
// BL_BROWSER=firefox): each page loaded, axe.run() on it, its violations written as JSON.
//   node axe_audit.js NODE_MODULES BASE_URL OUT_JSON PAGE...
'use strict';
const fs = require('fs');
const path = require('path');

async function main() {
  const [modules, base, out, ...pages] = process.argv.slice(2);
  const browser = await require(process.env.BL_BROWSER === 'firefox' ? './firefox.js' : './chromium.js')
    .launch(modules);
  const found = {};
  try {
    for (const name of pages) {
      const page = await browser.newPage();
      await page.goto(`${base}/${name}`);
      // A sample's page: audited once it has built its panel from the running program.
      if (name !== 'index.html' && name !== 'glossary.html')
        await page.waitForFunction(() => document.getElementById('method').options.length > 0, null,
                                   { timeout: 60000 });
      await page.addScriptTag({ path: path.join(modules, 'axe-core', 'axe.min.js') });
      const result = await page.evaluate(async () => {
        const r = await window.axe.run(document);
        return r.violations.map((v) => ({ id: v.id, impact: v.impact, help: v.help,
                                          nodes: v.nodes.slice(0, 3).map((n) => n.target.join(' ')) }));
      });
      found[name] = result;
      await page.close();
    }
  } finally {
    await browser.close();
  }
  fs.writeFileSync(out, JSON.stringify(found, null, 1));
}

main().catch((e) => { console.error(String(e && e.stack || e)); process.exit(1); });
