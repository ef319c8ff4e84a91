// The MVIP plugins for Open MCT: an object tree built from the server's
// telemetry dictionary (/api/dictionary), a realtime provider over the page's
// WebSocket, a historical provider (/api/history, thinned to the plot's
// width by the server), limits from the console's limit table, and the
// command panel object.
/* global MvipConnection, MvipCommandPanel */
/* exported MvipPlugin */
function MvipPlugin() {
  const NS = 'mvip.taxonomy';
  const ROOT = 'spacecraft';
  const PANEL = 'command-panel';
  const objectKey = (pointKey) => pointKey.replace(/[^A-Za-z0-9_]/g, '_');

  return function install(openmct) {
    const connection = new MvipConnection();
    window.mvip = { connection, requested: {} };  // for the browser tests
    const dictionary = fetch('/api/dictionary').then((r) => r.json());
    const byObjectKey = dictionary.then((d) => new Map(d.measurements.map((m) => [objectKey(m.key), m])));

    openmct.objects.addRoot({ namespace: NS, key: ROOT });
    openmct.types.addType('mvip.telemetry', { name: 'MVIP telemetry point', cssClass: 'icon-telemetry' });
    openmct.types.addType('mvip.command-panel', { name: 'MVIP command panel', cssClass: 'icon-command' });

    openmct.objects.addProvider(NS, {
      get: async (identifier) => {
        if (identifier.key === ROOT) {
          return { identifier, name: 'MVIP', type: 'folder', location: 'ROOT' };
        }
        if (identifier.key === PANEL) {
          return { identifier, name: 'Command panel', type: 'mvip.command-panel', location: `${NS}:${ROOT}` };
        }
        const m = (await byObjectKey).get(identifier.key);
        return {
          identifier, name: m.name, type: 'mvip.telemetry', location: `${NS}:${ROOT}`,
          telemetry: {
            key: m.key, source: m.source, limits: m.limits,
            values: [
              { key: 'value', name: m.name, unit: m.unit, format: 'float', hints: { range: 1 } },
              { key: 'utc', source: 'timestamp', name: 'Time', format: 'utc', hints: { domain: 1 } }
            ]
          }
        };
      }
    });
    openmct.composition.addProvider({
      appliesTo: (o) => o.identifier.namespace === NS && o.identifier.key === ROOT,
      load: async () => [{ namespace: NS, key: PANEL },
        ...(await dictionary).measurements.map((m) => ({ namespace: NS, key: objectKey(m.key) }))]
    });

    const isPoint = (o) => o.type === 'mvip.telemetry';
    openmct.telemetry.addProvider({
      supportsSubscribe: isPoint,
      subscribe: (o, callback) => connection.subscribe(o.telemetry.key, callback),
      supportsRequest: isPoint,
      request: async (o, options) => {
        const size = Math.max(100, Math.min(options.size || 2000, 20000));
        const url = `/api/history?key=${encodeURIComponent(o.telemetry.key)}&start=${options.start}&end=${options.end}&size=${size}`;
        const points = await (await fetch(url)).json();
        window.mvip.requested[o.telemetry.key] = (window.mvip.requested[o.telemetry.key] || 0) + points.length;
        return points;
      },
      supportsLimits: (o) => isPoint(o) && Boolean(o.telemetry.limits),
      getLimitEvaluator: (o) => ({
        evaluate: (datum) => {
          const v = Math.abs(datum.value);
          const l = o.telemetry.limits;
          const side = datum.value >= 0 ? 'upr' : 'lwr';
          if (v >= l.alarm) return { cssClass: `is-limit--${side} is-limit--red`, name: 'Alarm', low: -l.alarm, high: l.alarm };
          if (v >= l.warn) return { cssClass: `is-limit--${side} is-limit--yellow`, name: 'Warning', low: -l.warn, high: l.warn };
          return undefined;
        }
      }),
      getLimits: (o) => ({
        limits: async () => {
          const l = o.telemetry.limits;
          const band = (color, value) => ({ low: { color, value: -value }, high: { color, value } });
          return { WARNING: band('yellow', l.warn), DISTRESS: band('red', l.alarm) };
        }
      })
    });

    openmct.objectViews.addProvider({
      key: 'mvip.command-panel', name: 'Command panel', cssClass: 'icon-command',
      canView: (o) => o.type === 'mvip.command-panel',
      view: () => new MvipCommandPanel(connection)
    });
  };
}
