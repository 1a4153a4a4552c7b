// A scripted robot behind rosbridge (the v2 JSON protocol over a WebSocket on loopback): it
// accepts the server's connection, records what the server subscribes to, advertises and
// publishes, and publishes what the test tells it (a world model, a camera frame).

import { WebSocketServer } from 'ws';

export async function scriptedRobot() {
  const wss = new WebSocketServer({ host: '127.0.0.1', port: 0 });
  await new Promise((resolve) => wss.once('listening', resolve));
  const received = [];
  let socket = null;
  let connected;
  const connection = new Promise((resolve) => {
    connected = resolve;
  });
  wss.on('connection', (ws) => {
    socket = ws;
    ws.on('message', (data) => received.push(JSON.parse(String(data))));
    connected(ws);
  });
  const publish = (topic, msg) => {
    if (!socket) throw new Error('the server has not connected to the scripted robot');
    socket.send(JSON.stringify({ op: 'publish', topic, msg }));
  };
  return {
    url: `ws://127.0.0.1:${wss.address().port}`,
    received,
    connected: () => connection,
    /** The world model as the robot perceives it (`reconcile-world/1` in a `std_msgs/String`). */
    publishWorld: (world) =>
      publish('/reconcile/world_model', { data: JSON.stringify({ format: 'reconcile-world/1', ...world }) }),
    /** A camera frame (`sensor_msgs/CompressedImage`, the JPEG's bytes in base64). */
    publishFrame: (jpegBase64) =>
      publish('/camera/image/compressed', { header: {}, format: 'jpeg', data: jpegBase64 }),
    /** Drops the link as a robot that loses its network would. */
    drop: () => socket?.terminate(),
    close: () =>
      new Promise((resolve) => {
        for (const client of wss.clients) client.terminate();
        wss.close(resolve);
      }),
  };
}
