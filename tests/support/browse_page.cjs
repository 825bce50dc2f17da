// Opens a page in headless Chromium and evaluates a JavaScript expression in it, for the viewer's
// tests: node browse_page.cjs PAGE EXPRESSION prints one JSON object, {"errors": [...], "result": ...}:
// every console error and uncaught exception of the page, and the expression's value once the page
// has loaded (an expression that throws is an error too). Chromium: $CHROMIUM, else /usr/bin/chromium.
// puppeteer-core comes from the viewer's npm packages (exporters/viewer/package-lock.json).
const fs = require('fs');
const os = require('os');
const path = require('path');
const { pathToFileURL } = require('url');
const puppeteer = require(path.join(__dirname, '..', '..', 'exporters', 'viewer', 'node_modules', 'puppeteer-core'));

async function main() {
  const [page_file, expression] = process.argv.slice(2);
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'foonkb-chromium-'));
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    userDataDir: profile,
    // No network, no background services; WebGL from the software renderer (no GPU here).
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
           '--disable-sync', '--no-first-run', '--disable-quic', '--enable-unsafe-swiftshader', '--use-angle=swiftshader'],
  });
  const errors = [];
  const requests = [];
  let result = null;
  try {
    const page = await browser.newPage();
    page.on('console', (message) => { if (message.type() === 'error') errors.push(`console: ${message.text()}`); });
    page.on('pageerror', (error) => errors.push(`exception: ${error.message}`));
    page.on('request', (request) => { if (!request.url().startsWith('file:')) requests.push(request.url()); });
    await page.setViewport({ width: 1280, height: 800 });
    await page.goto(pathToFileURL(path.resolve(page_file)).href, { waitUntil: 'load' });
    try {
      result = await page.evaluate(expression);
    } catch (error) {
      errors.push(`evaluate: ${error.message}`);
    }
  } finally {
    await browser.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
  process.stdout.write(JSON.stringify({ errors, requests, result }) + '\n');
}

main().catch((error) => {
  process.stderr.write(`browse_page: ${error.stack || error}\n`);
  process.exit(1);
});
