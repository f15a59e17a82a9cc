// Script errors of the page, kept from the first script on: shown in a banner (a page that fails
// should say so rather than sit blank) and reported by the test hook.
'use strict';

const PageErrors = (() => {
  const list = [];

  function show() {
    const banner = document.getElementById('errors');
    if (!banner) return;
    banner.hidden = false;
    banner.textContent = `The page failed: ${list.join(' | ')}`;
  }

  function add(message) {
    list.push(String(message));
    if (typeof document !== 'undefined' && document.readyState !== 'loading') show();
  }

  if (typeof window !== 'undefined') {
    window.addEventListener('error', (e) => add(e.error ? e.error.stack || e.error.message : e.message));
    window.addEventListener('unhandledrejection', (e) => add(e.reason && e.reason.stack ? e.reason.stack : e.reason));
  }
  return { list, add };
})();

if (typeof module === 'object') module.exports = PageErrors;
