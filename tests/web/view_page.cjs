// usage: node view_page.cjs URL SCOUTS SCREENSHOT
// gs-view's page in headless Chromium (puppeteer-core): it draws the grid with every
// scout; the noise control is moved to p = 0.3 with the keyboard and applied; the BER
// the page shows for every scout must follow (0.25 to 0.35). Writes the screenshot,
// prints the BERs; exit 0, 1 on a failure, 77 (skip) without Chromium or the npm package.
const fs = require('fs');
let puppeteer;
try { puppeteer = require('puppeteer-core'); } catch (e) {
  console.log('SKIP: puppeteer-core missing: run npm ci in tests/web'); process.exit(77);
}
const chromium = process.env.CHROMIUM || '/usr/bin/chromium';
if (!fs.existsSync(chromium)) { console.log(`SKIP: ${chromium} missing: apt-get install chromium`); process.exit(77); }
const [url, scouts, shot] = [process.argv[2], Number(process.argv[3]), process.argv[4]];

(async () => {
  const browser = await puppeteer.launch({ executablePath: chromium,
    args: ['--no-sandbox', '--disable-gpu', '--disable-component-update'] });
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1180, height: 540 });
    await page.goto(url, { waitUntil: 'load' });
    await page.waitForFunction((m) => window.gsView.meta && window.gsView.drawnScouts === m, { timeout: 20000 }, scouts);
    await page.select('#model', 'bsc');
    await page.focus('#p');
    for (let i = 0; i < 30; i++) await page.keyboard.press('ArrowRight');  // 0 -> 0.30 in steps of 0.01
    const p = await page.$eval('#p', (e) => e.value);
    if (Number(p) !== 0.3) throw new Error(`the slider says ${p}`);
    await page.click('#apply');
    await page.waitForFunction((m) => {
      for (let i = 1; i <= m; i++) {
        const b = window.gsView.berNow[i];
        if (!(b > 0.25 && b < 0.35)) return false;
      }
      return window.gsView.channel.includes('0.3');
    }, { timeout: 30000, polling: 200 }, scouts);
    await new Promise((r) => setTimeout(r, 1500));  // a few more steps drawn, ghosts among them
    const shown = await page.evaluate((m) => {
      const out = {};
      for (let i = 1; i <= m; i++) out[i] = document.getElementById(`ber-${i}`).textContent;
      return { ber: out, channel: window.gsView.channel, steps: window.gsView.stepsShown };
    }, scouts);
    await page.screenshot({ path: shot });
    console.log(JSON.stringify(shown));
  } finally {
    await browser.close();
  }
})().catch((e) => { console.log(`FAIL: ${e.message}`); process.exit(1); });
