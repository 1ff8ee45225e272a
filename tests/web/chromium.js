// Debian's chromium, headless, with SwiftShader's WebGL 2, as every page script here opens it
// (tests/web/page_driver.js, tests/bench/page_frame_time.js); BL_CHROMIUM names another binary.
'use strict';
const path = require('path');

function launch(playwrightDir) {
  const { chromium } = require(path.join(playwrightDir, 'playwright-core'));
  return chromium.launch({
    executablePath: process.env.BL_CHROMIUM || '/usr/bin/chromium',
    args: ['--headless=new', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox',
      '--ignore-gpu-blocklist'],
  });
}

module.exports = { launch };
