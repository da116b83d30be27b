// A minimal PNG decoder for the viewer test's screenshots: 8-bit greyscale, RGB or RGBA
// (colour types 0, 2, 6), not interlaced, which is what chromium writes. Returns
// { width, height, data } with data as RGBA bytes, row-major from the top left.
import zlib from "node:zlib";

const SIGNATURE = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);

export function decodePng(buffer) {
  if (buffer.length < 8 || !buffer.subarray(0, 8).equals(SIGNATURE)) {
    throw new Error("not a PNG file (bad signature)");
  }
  let width = 0, height = 0, bitDepth = 0, colourType = 0, interlace = 0;
  const idat = [];
  for (let at = 8; at + 8 <= buffer.length;) {
    const length = buffer.readUInt32BE(at);
    const type = buffer.toString("latin1", at + 4, at + 8);
    const body = buffer.subarray(at + 8, at + 8 + length);
    if (type === "IHDR") {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      bitDepth = body[8];
      colourType = body[9];
      interlace = body[12];
    } else if (type === "IDAT") {
      idat.push(body);
    } else if (type === "IEND") {
      break;
    }
    at += 12 + length;  // length, type, body, CRC
  }
  const channels = { 0: 1, 2: 3, 6: 4 }[colourType];
  if (bitDepth !== 8 || channels === undefined || interlace !== 0) {
    throw new Error("unsupported PNG: bit depth " + bitDepth + ", colour type " + colourType +
                    ", interlace " + interlace + " (only 8-bit grey/RGB/RGBA, not interlaced)");
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  if (raw.length !== height * (stride + 1)) throw new Error("PNG image data has the wrong size");
  const pixels = Buffer.alloc(height * stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const out = pixels.subarray(y * stride, (y + 1) * stride);
    const up = y > 0 ? pixels.subarray((y - 1) * stride, y * stride) : null;
    for (let i = 0; i < stride; ++i) {
      const a = i >= channels ? out[i - channels] : 0;      // left
      const b = up ? up[i] : 0;                              // above
      const c = up && i >= channels ? up[i - channels] : 0;  // above left
      let v;
      switch (filter) {
        case 0: v = line[i]; break;
        case 1: v = line[i] + a; break;
        case 2: v = line[i] + b; break;
        case 3: v = line[i] + ((a + b) >> 1); break;
        case 4: {
          const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
          v = line[i] + (pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
          break;
        }
        default: throw new Error("bad PNG filter type " + filter + " in row " + y);
      }
      out[i] = v & 0xff;
    }
  }
  const data = Buffer.alloc(width * height * 4);
  for (let p = 0; p < width * height; ++p) {
    const s = p * channels;
    if (channels === 1) {
      data[4 * p] = data[4 * p + 1] = data[4 * p + 2] = pixels[s];
      data[4 * p + 3] = 255;
    } else {
      data[4 * p] = pixels[s];
      data[4 * p + 1] = pixels[s + 1];
      data[4 * p + 2] = pixels[s + 2];
      data[4 * p + 3] = channels === 4 ? pixels[s + 3] : 255;
    }
  }
  return { width, height, data };
}
