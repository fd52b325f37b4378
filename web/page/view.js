// The 3D view (three.js): the reference frame, the rotated body frame whose axes are the
// matrix columns n, o, a, the frames after the first and second elementary rotation, and a
// gimbal of three nested rings. Every orientation is a quaternion computed by gimbal's core
// (the scene member of the module's answer); this file only places objects.

import * as THREE from "./vendor/three.module.js";

const AXIS_COLORS = { x: 0xd0342c, y: 0x2e8b3a, z: 0x1f5fbf };
const UNIT = { x: new THREE.Vector3(1, 0, 0), y: new THREE.Vector3(0, 1, 0), z: new THREE.Vector3(0, 0, 1) };

/// Draws `text` into a label's canvas, the font shrunk so that a longer label ("x N") fits.
function drawLabel(canvas, text, color) {
  const ctx = canvas.getContext("2d");
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  ctx.font = "bold 44px DejaVu Sans, sans-serif";
  const width = ctx.measureText(text).width;
  if (width > 120) ctx.font = `bold ${Math.floor(44 * 120 / width)}px DejaVu Sans, sans-serif`;
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  ctx.fillStyle = color;
  ctx.fillText(text, 64, 34);
}

/// A label's text, redrawn only when it changes.
function setLabel(sprite, text) {
  if (sprite.userData.text === text) return;
  sprite.userData.text = text;
  drawLabel(sprite.material.map.image, text, sprite.userData.color);
  sprite.material.map.needsUpdate = true;
}

function label(text, color, size = 0.2) {
  const canvas = document.createElement("canvas");
  canvas.width = 128;
  canvas.height = 64;
  drawLabel(canvas, text, color);
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, depthTest: false, transparent: true }));
  sprite.scale.set(size * 2, size, 1);
  sprite.renderOrder = 10;
  sprite.userData = { text, color };
  return sprite;
}

function hex(color) { return "#" + color.toString(16).padStart(6, "0"); }

/// Three arrows along the local axes, labelled; `names` maps x, y, z to the label text.
/// group.userData.labels holds the three label sprites.
function frame(names, length, opacity, headScale = 1) {
  const group = new THREE.Group();
  group.userData.labels = [];
  for (const axis of ["x", "y", "z"]) {
    const color = AXIS_COLORS[axis];
    const arrow = new THREE.ArrowHelper(UNIT[axis], new THREE.Vector3(), length, color, 0.12 * headScale, 0.06 * headScale);
    for (const m of [arrow.line.material, arrow.cone.material]) {
      m.transparent = opacity < 1;
      m.opacity = opacity;
    }
    group.add(arrow);
    const l = label(names[axis], hex(color), opacity < 1 ? 0.14 : 0.2);
    l.material.opacity = Math.max(opacity, 0.6);
    l.position.copy(UNIT[axis]).multiplyScalar(length + 0.12);
    group.add(l);
    group.userData.labels.push(l);
  }
  return group;
}

export function createView(canvas, { onDrag }) {
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(canvas.width, canvas.height, false);
  renderer.setClearColor(0xf7f8fa, 1);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(38, canvas.width / canvas.height, 0.1, 50);
  camera.up.set(0, 0, 1); // z up, as in robotics
  camera.position.set(4.6, 2.85, 2.55);
  camera.lookAt(0, 0, 0);
  scene.add(new THREE.AmbientLight(0xffffff, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(3, 2, 5);
  scene.add(sun);

  // Reference frame: thin lines, labelled x y z.
  const reference = new THREE.Group();
  const referenceLabels = [];
  for (const axis of ["x", "y", "z"]) {
    const geometry = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), UNIT[axis].clone().multiplyScalar(1.7)]);
    reference.add(new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: AXIS_COLORS[axis], transparent: true, opacity: 0.55 })));
    const l = label(axis, hex(AXIS_COLORS[axis]), 0.16);
    l.position.copy(UNIT[axis]).multiplyScalar(1.82);
    reference.add(l);
    referenceLabels.push(l);
  }
  scene.add(reference);

  // The body: its axes are the matrix columns n, o, a.
  // Everything that shows the rotation (body, intermediate frames, step axis, gimbal) is
  // carried by `carrier`, placed at the translation p (scene.p_shown).
  const carrier = new THREE.Group();
  scene.add(carrier);
  const body = new THREE.Group();
  const bodyFrame = frame({ x: "n", y: "o", z: "a" }, 1.15, 1, 1.5);
  body.add(bodyFrame);
  const slab = new THREE.Mesh(new THREE.BoxGeometry(0.9, 0.55, 0.14),
    new THREE.MeshStandardMaterial({ color: 0xc9a25a, metalness: 0.1, roughness: 0.6, transparent: true, opacity: 0.85 }));
  body.add(slab);
  carrier.add(body);

  // Frames after the first and second elementary rotation: x' y' z', x'' y'' z''.
  const intermediate = [frame({ x: "x'", y: "y'", z: "z'" }, 0.75, 0.35), frame({ x: "x''", y: "y''", z: "z''" }, 0.75, 0.35)];
  const framesGroup = new THREE.Group();
  framesGroup.add(...intermediate);
  carrier.add(framesGroup);

  // The axis of the elementary rotation in progress (step animation).
  const stepAxis = new THREE.ArrowHelper(UNIT.x, new THREE.Vector3(), 1.5, 0xe0a000, 0.14, 0.08);
  stepAxis.visible = false;
  carrier.add(stepAxis);

  // Gimbal: three nested rings; ring k is turned by the first k rotations of the intrinsic
  // form; its plane holds its pivot axis (marked by two knobs) and the next ring's.
  const gimbal = new THREE.Group();
  const rings = [1.62, 1.46, 1.3].map((radius) => {
    const group = new THREE.Group();
    const material = new THREE.MeshStandardMaterial({ color: 0x888888, metalness: 0.3, roughness: 0.5, transparent: true, opacity: 0.7 });
    const torus = new THREE.Mesh(new THREE.TorusGeometry(radius, 0.022, 10, 96), material);
    const knobs = [1, -1].map(() => new THREE.Mesh(new THREE.SphereGeometry(0.045, 12, 8), material));
    group.add(torus, ...knobs);
    gimbal.add(group);
    return { group, torus, knobs, radius, material };
  });
  carrier.add(gimbal);

  // The translation p: an arrow from the reference origin to the body origin.
  const PURPLE = 0x7b2d8e;
  const pArrow = new THREE.ArrowHelper(UNIT.x, new THREE.Vector3(), 1, PURPLE, 0.16, 0.09);
  const pLabel = label("p", hex(PURPLE), 0.22);
  // Drawn over the body and the rings, so p stays visible where it passes behind them.
  for (const m of [pArrow.line.material, pArrow.cone.material]) m.depthTest = false;
  pArrow.line.renderOrder = pArrow.cone.renderOrder = 9;
  pArrow.visible = pLabel.visible = false;
  scene.add(pArrow, pLabel);
  const cameraOffset = camera.position.clone();
  const target = new THREE.Vector3();

  let pending = null;
  // Drawing waits for the next frame (SwiftShader draws on the CPU), so an input change
  // updates the numbers at once and the picture once per frame.
  let frameRequested = false;
  const render = () => {
    if (frameRequested) return;
    frameRequested = true;
    requestAnimationFrame(() => {
      frameRequested = false;
      renderer.render(scene, camera);
    });
  };

  function setQuaternion(object, xyzw) { object.quaternion.set(xyzw[0], xyzw[1], xyzw[2], xyzw[3]); }

  function placeRings(list) {
    list.forEach((r, k) => {
      const ring = rings[k];
      setQuaternion(ring.group, r.q);
      // TorusGeometry lies in its xy plane: turn it so its normal is the ring's normal axis.
      ring.torus.rotation.set(r.normal === "y" ? Math.PI / 2 : 0, r.normal === "x" ? Math.PI / 2 : 0, 0);
      ring.knobs.forEach((knob, i) => knob.position.copy(UNIT[r.pivot]).multiplyScalar(i ? -ring.radius : ring.radius));
      ring.material.color.setHex(AXIS_COLORS[r.pivot]);
    });
  }

  let current = null;
  const view = {
    body, camera, renderer, scene, rings, carrier, pArrow, referenceLabels, bodyLabels: bodyFrame.userData.labels,
    setScene(s) {
      current = s;
      setQuaternion(body, s.body);
      const p = new THREE.Vector3(s.p_shown[0], s.p_shown[1], s.p_shown[2]);
      carrier.position.copy(p);
      const moved = p.lengthSq() > 0;
      pArrow.visible = pLabel.visible = moved;
      if (moved) {
        const length = p.length();
        pArrow.setDirection(p.clone().divideScalar(length));
        pArrow.setLength(length, Math.min(0.16, 0.4 * length), Math.min(0.09, 0.25 * length));
        pLabel.position.copy(p).multiplyScalar(0.5).add(new THREE.Vector3(0, 0, 0.16));
      }
      // The camera looks at the middle of p, from farther when the body is moved.
      target.copy(p).multiplyScalar(0.5);
      camera.position.copy(cameraOffset).multiplyScalar(moved ? 1.3 : 1).add(target);
      camera.lookAt(target);
      // With frames, each axis also carries its direction letter in the output frames.
      const world = s.world_labels || [], bodyLetters = s.body_labels || [];
      referenceLabels.forEach((l, k) => setLabel(l, world.length ? `${"xyz"[k]} ${world[k]}` : "xyz"[k]));
      bodyFrame.userData.labels.forEach((l, k) => setLabel(l, bodyLetters.length ? `${"noa"[k]} ${bodyLetters[k]}` : "noa"[k]));
      intermediate.forEach((f, k) => setQuaternion(f, s.frames[k]));
      placeRings(s.rings);
      render();
    },
    setStep(step) {
      if (!step) {
        stepAxis.visible = false;
        if (current) {
          setQuaternion(body, current.body);
          placeRings(current.rings);
        }
      } else {
        setQuaternion(body, step.q);
        placeRings(step.rings);
        stepAxis.visible = true;
        stepAxis.setDirection(new THREE.Vector3(step.axis[0], step.axis[1], step.axis[2]));
      }
      render();
    },
    setVisible({ gimbal: g, frames: f }) {
      if (g !== undefined) gimbal.visible = g;
      if (f !== undefined) framesGroup.visible = f;
      render();
    },
    rendererString() {
      const gl = renderer.getContext();
      const info = gl.getExtension("WEBGL_debug_renderer_info");
      return gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER);
    },
    render,
  };

  // Drag (arcball): the core turns the body about the screen axis perpendicular to the drag.
  let last = null;
  canvas.addEventListener("pointerdown", (e) => {
    last = [e.clientX, e.clientY];
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener("pointermove", (e) => {
    if (!last) return;
    const dx = e.clientX - last[0], dy = e.clientY - last[1];
    last = [e.clientX, e.clientY];
    if (!pending) {
      pending = [0, 0];
      requestAnimationFrame(() => {
        const [px, py] = pending;
        pending = null;
        if (px || py) onDrag(px, py, camera.quaternion.toArray());
      });
    }
    pending[0] += dx;
    pending[1] += dy;
  });
  const end = () => { last = null; };
  canvas.addEventListener("pointerup", end);
  canvas.addEventListener("pointercancel", end);
  canvas.addEventListener("keydown", (e) => {
    const moves = { ArrowLeft: [-10, 0], ArrowRight: [10, 0], ArrowUp: [0, -10], ArrowDown: [0, 10] };
    if (moves[e.key]) {
      e.preventDefault();
      onDrag(moves[e.key][0], moves[e.key][1], camera.quaternion.toArray());
    }
  });
  render();
  return view;
}
