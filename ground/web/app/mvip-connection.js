// The page's one WebSocket to mvip-ground serve: live points ({type:
// "points"}) to the subscribers of each key, the panel state ({type:
// "panel"}) to the command panels. Reconnects after a second when the server
// goes away, so a restarted server is picked up without a reload.
/* exported MvipConnection */
class MvipConnection {
  constructor() {
    this.subscribers = new Map();   // key -> Set of callbacks
    this.panelListeners = new Set();
    this.delivered = {};            // key -> points handed to Open MCT (the browser test reads it)
    this.lastPanel = null;
    this.token = new URLSearchParams(window.location.search).get('token') || '';
    this.open();
  }
  open() {
    this.socket = new WebSocket(`ws://${window.location.host}/ws`);
    this.socket.onmessage = (e) => this.receive(JSON.parse(e.data));
    this.socket.onclose = () => setTimeout(() => this.open(), 1000);
  }
  receive(message) {
    if (message.type === 'points') {
      for (const p of message.points) {
        const subs = this.subscribers.get(p.id);
        if (!subs) continue;
        this.delivered[p.id] = (this.delivered[p.id] || 0) + 1;
        subs.forEach((cb) => cb(p));
      }
    } else if (message.type === 'panel') {
      this.lastPanel = message.panel;
      this.panelListeners.forEach((cb) => cb(message.panel));
    }
  }
  subscribe(key, callback) {
    if (!this.subscribers.has(key)) this.subscribers.set(key, new Set());
    this.subscribers.get(key).add(callback);
    return () => this.subscribers.get(key).delete(callback);
  }
  onPanel(callback) {
    this.panelListeners.add(callback);
    if (this.lastPanel) callback(this.lastPanel);
    return () => this.panelListeners.delete(callback);
  }
  // POST /api/command with the run's token; resolves to {ok, status, body}.
  async command(name) {
    const res = await fetch('/api/command', {
      method: 'POST', headers: { 'Content-Type': 'application/json', 'X-MVIP-Token': this.token },
      body: JSON.stringify({ command: name })
    });
    return { ok: res.ok, status: res.status, body: await res.json() };
  }
}
