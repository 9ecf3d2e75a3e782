window.tdErrors = [];
window.tdPending = [];
window.tdShowError = function (m) {
  var box = document.getElementById('td-errors');
  if (!box) return false;
  var d = document.createElement('div');
  d.className = 'td-error';
  d.textContent = m;
  box.appendChild(d);
  box.hidden = false;
  return true;
};
window.tdReportError = function (m) {
  m = String(m);
  window.tdErrors.push(m);
  if (!window.tdShowError(m)) window.tdPending.push(m);
};
window.onerror = function (msg, src, line, col) {
  window.tdReportError(msg + (line ? ' (line ' + line + ', column ' + col + ')' : ''));
};
window.addEventListener('unhandledrejection', function (e) {
  var r = e.reason;
  window.tdReportError('unhandled promise rejection: ' + (r && r.message ? r.message : r));
});
document.addEventListener('DOMContentLoaded', function () {
  window.tdPending.forEach(window.tdShowError);
  window.tdPending = [];
});
