// The live page's tap on the microphone: every render quantum of its first channel, to the page.
class Microphone extends AudioWorkletProcessor {
  process(inputs) {
    const channel = inputs[0][0];
    if (channel) this.port.postMessage(channel.slice(0));
    return true;
  }
}
registerProcessor("microphone", Microphone);
