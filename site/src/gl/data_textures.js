// Data slots of the manifest as textures: the blue noise of shaders/data/ (rows from the
// bottom, GL order, so no flip), shared by every pipeline.
import { DataTexture, FloatType, NearestFilter, RGBAFormat, RepeatWrapping } from "three";
import noise from "../../../shaders/data/blue_noise.json";

let texture = null;

export function blueNoiseTexture() {
  if (texture) return texture;
  const n = noise.size;
  const data = new Float32Array(n * n * 4);
  noise.values.forEach((row, y) =>
    row.forEach((v, x) => {
      const i = (y * n + x) * 4;
      data[i] = data[i + 1] = data[i + 2] = v;
      data[i + 3] = 1;
    }),
  );
  texture = new DataTexture(data, n, n, RGBAFormat, FloatType);
  texture.minFilter = texture.magFilter = NearestFilter;
  texture.wrapS = texture.wrapT = RepeatWrapping;
  texture.needsUpdate = true;
  return texture;
}
