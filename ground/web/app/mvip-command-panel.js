// The command panel: LEVITATE, ISOLATE, CALIBRATE, LOCK and the fault
// acknowledgement, each command's verifier stages and reason as health sends
// them (the same acks `mvip-ground mode` follows), the mode, coil health and
// component health at a glance, the limit flags and the event log.
/* exported MvipCommandPanel */
class MvipCommandPanel {
  constructor(connection) {
    this.connection = connection;
  }
  show(element) {
    this.root = document.createElement('div');
    this.root.className = 'mvip-panel';
    this.root.innerHTML = `
      <section class="mvip-commands">
        ${['LEVITATE', 'ISOLATE', 'CALIBRATE', 'LOCK', 'ACK_FAULT'].map((c) =>
          `<button class="c-button" data-command="${c}">${c.replace('_', ' ')}</button>`).join('')}
        <span class="mvip-reply"></span>
      </section>
      <section class="mvip-glance"></section>
      <section><h3>Commands</h3><table class="mvip-acks"></table></section>
      <section><h3>Limits</h3><ul class="mvip-limits"></ul></section>
      <section><h3>Components</h3><table class="mvip-components"></table></section>
      <section><h3>Events</h3><ol class="mvip-events"></ol></section>`;
    this.root.querySelectorAll('button[data-command]').forEach((b) =>
      b.addEventListener('click', () => this.send(b.dataset.command)));
    element.appendChild(this.root);
    this.stop = this.connection.onPanel((p) => this.render(p));
  }
  async send(name) {
    const reply = this.root.querySelector('.mvip-reply');
    reply.textContent = `${name}: sending`;
    const r = await this.connection.command(name);
    reply.textContent = r.ok ? `${name}: sent` : `${name}: refused (${r.status}): ${r.body.error}`;
    reply.dataset.status = r.status;
  }
  render(p) {
    const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
    const mask = p.coil_health_mask === null ? '?' : Number(p.coil_health_mask).toString(2).padStart(8, '0');
    this.root.querySelector('.mvip-glance').innerHTML =
      `<span class="mvip-mode" data-mode="${esc(p.mode)}">mode ${esc(p.mode ?? 'unknown')}</span>
       <span>coils ${mask}</span><span>source ${esc(p.source)}</span><span>commanding ${esc(p.commanding)}</span>`;
    const name = (a) => (a.kind === 'ACK_FAULT' ? 'ACK_FAULT' : a.requested_mode === 'LOCKED' ? 'LOCK' : a.requested_mode);
    this.root.querySelector('.mvip-acks').innerHTML = p.acks.slice(-12).reverse().map((a) =>
      `<tr class="mvip-ack" data-command="${esc(name(a))}" data-stage="${esc(a.stage)}"><td>${esc(a.command_id)}</td>
       <td>${esc(name(a))}</td><td>${esc(a.stage)}</td><td>${esc(a.reason)}</td></tr>`).join('');
    this.root.querySelector('.mvip-limits').innerHTML = p.limits.flags.length === 0 ? '<li>all ok</li>'
      : p.limits.flags.map((f) => `<li class="mvip-limit is-limit--${f.level === 'ALARM' ? 'red' : 'yellow'}"
           data-quantity="${esc(f.quantity)}" data-level="${esc(f.level)}">${esc(f.level)} ${esc(f.quantity)}: ${esc(f.text)}</li>`).join('');
    this.root.querySelector('.mvip-components').innerHTML = p.components.map((c) =>
      `<tr data-component="${esc(c.name)}" data-state="${esc(c.state)}" data-faults="${esc(c.fault_bits)}"><td>${esc(c.name)}</td><td>${esc(c.state)}</td>
       <td>${Number(c.cpu_percent).toFixed(1)} %</td><td>${esc(c.detail)}</td></tr>`).join('');
    this.root.querySelector('.mvip-events').innerHTML = p.events.slice(-15).reverse().map((e) =>
      `<li class="mvip-event" data-severity="${esc(e.severity)}">${esc(e.source)} ${esc(e.code)}: ${esc(e.text)}</li>`).join('');
  }
  destroy() {
    if (this.stop) this.stop();
  }
}
