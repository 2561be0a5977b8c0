// Runs the binding off the page's thread: the page stays responsive while a simulation runs.
// Each message is {id, call, argument}; the reply is {id, result, ms}, `ms` the time of the
// binding's call (simulation and its JSON), measured here.
import init, { run, settings, friction_models } from "./pkg/stiction_web.js";

const calls = { run, settings, friction_models };
const ready = init();

self.onmessage = async (event) => {
  await ready;
  const { id, call, argument } = event.data;
  const start = performance.now();
  const text = calls[call](argument);
  const ms = performance.now() - start;
  self.postMessage({ id, result: JSON.parse(text), ms });
};
