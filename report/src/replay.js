// The 3-D replay: the geoms MuJoCo simulated (the robot's collision shapes, its URDF geoms, every obstacle
// as MuJoCo saw it: boxes, spheres, cylinders, meshes, occupancy boxes), placed at each frame by the body
// poses the C++ side computed with MuJoCo's forward kinematics from the executed joint angles; the planned
// TCP path; contacts at the current frame; links whose joint breaks a limit at the current frame in red.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { float32s, int32s, mask } from './data.js';

const KIND_COLOUR = { scene: 0x8fa3b8, robot_shape: 0xf0a030, robot_visual: 0xb8b8b8 };
const KIND_OPACITY = { scene: 0.3, robot_shape: 1.0, robot_visual: 0.45 };

function geometryOf(g, meshes) {
  const [a, b, c] = g.size;
  switch (g.type) {
    case 'box': return new THREE.BoxGeometry(2 * a, 2 * b, 2 * c);
    case 'sphere': return new THREE.SphereGeometry(a, 20, 14);
    case 'ellipsoid': return new THREE.SphereGeometry(1, 20, 14).scale(a, b, c);
    // three's capsules and cylinders stand along y, MuJoCo's along z.
    case 'capsule': return new THREE.CapsuleGeometry(a, 2 * b, 8, 16).rotateX(Math.PI / 2);
    case 'cylinder': return new THREE.CylinderGeometry(a, a, 2 * b, 24).rotateX(Math.PI / 2);
    case 'mesh': {
      const m = meshes[g.mesh];
      const geom = new THREE.BufferGeometry();
      geom.setAttribute('position', new THREE.BufferAttribute(float32s(m.vertices), 3));
      geom.setIndex(new THREE.BufferAttribute(new Uint32Array(int32s(m.faces)), 1));
      geom.computeVertexNormals();
      return geom;
    }
    default: return null;
  }
}

function webglAvailable() {
  try {
    const c = document.createElement('canvas');
    return !!(c.getContext('webgl2') || c.getContext('webgl'));
  } catch (e) {
    return false;
  }
}

export class Replay {
  constructor(parent, data) {
    this.data = data;
    this.frames = float32s(data.t).length;
    this.bodies = data.bodies;
    this.poses = float32s(data.poses);
    if (!webglAvailable()) {
      parent.append('This browser offers no WebGL: the 3-D replay cannot be drawn (the plots below still are).');
      this.renderer = null;
      return;
    }
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    parent.append(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f5f7);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(2, -3, 4);
    this.scene.add(sun);
    this.camera = new THREE.PerspectiveCamera(40, 16 / 9, 0.01, 100);
    this.camera.up.set(0, 0, 1);  // MuJoCo's z is up
    this.bodyNodes = [];
    for (let b = 0; b < this.bodies; ++b) {
      const node = new THREE.Group();
      node.matrixAutoUpdate = true;
      this.scene.add(node);
      this.bodyNodes.push(node);
    }
    this.jointMaterials = data.joint_violated.map(() => []);
    this.geomMaterials = [];
    const box = new THREE.Box3();
    for (const g of data.geoms) {
      const geometry = geometryOf(g, data.meshes);
      if (!geometry) { this.geomMaterials.push(null); continue; }
      const material = new THREE.MeshStandardMaterial({
        color: KIND_COLOUR[g.kind], transparent: KIND_OPACITY[g.kind] < 1, opacity: KIND_OPACITY[g.kind],
        roughness: 0.7, metalness: 0.05, depthWrite: KIND_OPACITY[g.kind] === 1,
      });
      material.userData.base = material.color.clone();
      const mesh = new THREE.Mesh(geometry, material);
      mesh.renderOrder = g.kind === 'scene' ? 2 : 1;  // the robot first, seen through the obstacles
      mesh.position.fromArray(g.pos);
      mesh.quaternion.set(g.quat[1], g.quat[2], g.quat[3], g.quat[0]);  // MuJoCo stores w first
      (g.body >= 0 ? this.bodyNodes[g.body] : this.scene).add(mesh);
      if (g.body < 0) box.expandByObject(mesh);
      this.geomMaterials.push(material);
      if (g.joint >= 0) this.jointMaterials[g.joint].push(material);
    }
    this.addPath(float32s(data.tcp_planned), 0xff7a00);
    this.tcpMarker = new THREE.Mesh(new THREE.SphereGeometry(0.012, 12, 8),
      new THREE.MeshBasicMaterial({ color: 0x0050d0 }));
    this.scene.add(this.tcpMarker);
    this.tcpExecuted = float32s(data.tcp_executed);
    this.contactGroup = new THREE.Group();
    this.scene.add(this.contactGroup);
    this.contactsAt = new Map();
    for (const c of data.contacts) {
      if (!this.contactsAt.has(c.k)) this.contactsAt.set(c.k, []);
      this.contactsAt.get(c.k).push(c);
    }
    this.jointViolated = data.joint_violated.map(mask);
    this.setFrame(0);
    // Frame the robot's sweep (every drawn body and the TCP over all frames), seen along the video's camera
    // axis when there is one: the obstacles around it stay in view, and zooming out shows the rest.
    const sweep = new THREE.Box3();
    const p = new THREE.Vector3();
    for (let k = 0; k < this.frames; ++k) sweep.expandByPoint(p.fromArray(this.tcpExecuted, 3 * k));
    for (let o = 0; o + 2 < this.poses.length; o += 7) sweep.expandByPoint(p.fromArray(this.poses, o));
    if (sweep.isEmpty()) sweep.copy(box);
    const centre = sweep.getCenter(new THREE.Vector3());
    const size = Math.max(0.6, sweep.getSize(new THREE.Vector3()).length());
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    const forward = data.camera ? new THREE.Vector3().fromArray(data.camera.forward).normalize()
      : new THREE.Vector3(-0.6, 0.75, -0.45).normalize();
    if (data.camera) this.camera.fov = data.camera.fovy;
    const distance = 0.8 * size / Math.tan(0.5 * this.camera.fov * Math.PI / 180);
    this.camera.position.copy(centre).addScaledVector(forward, -distance);
    this.controls.target.copy(centre);
    this.controls.addEventListener('change', () => this.draw());
    this.controls.update();
    this.resize(parent.clientWidth);
  }

  addPath(points, colour) {
    const geom = new THREE.BufferGeometry();
    geom.setAttribute('position', new THREE.BufferAttribute(points, 3));
    this.scene.add(new THREE.Line(geom, new THREE.LineBasicMaterial({ color: colour, linewidth: 2 })));
  }

  resize(width) {
    if (!this.renderer) return;
    const w = Math.max(320, width), h = Math.round(w * 9 / 16);
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.draw();
  }

  setFrame(k) {
    if (!this.renderer) return;
    for (let b = 0; b < this.bodies; ++b) {
      const o = 7 * (k * this.bodies + b);
      const node = this.bodyNodes[b];
      node.position.set(this.poses[o], this.poses[o + 1], this.poses[o + 2]);
      node.quaternion.set(this.poses[o + 4], this.poses[o + 5], this.poses[o + 6], this.poses[o + 3]);
    }
    for (const m of this.geomMaterials) if (m) m.color.copy(m.userData.base);
    this.jointViolated.forEach((v, j) => {
      if (v[k]) for (const m of this.jointMaterials[j]) m.color.set(0xe02020);
    });
    this.contactGroup.clear();
    for (const c of this.contactsAt.get(k) || []) {
      const dot = new THREE.Mesh(new THREE.SphereGeometry(0.02, 12, 8),
        new THREE.MeshBasicMaterial({ color: c.d < 0 ? 0xe00000 : 0xffb000 }));
      dot.position.fromArray(c.p);
      this.contactGroup.add(dot);
      for (const g of c.g) if (g >= 0 && this.geomMaterials[g]) this.geomMaterials[g].color.set(0xe02020);
    }
    this.tcpMarker.position.fromArray(this.tcpExecuted, 3 * k);
    this.draw();
  }

  draw() {
    if (this.renderer) this.renderer.render(this.scene, this.camera);
  }
}
