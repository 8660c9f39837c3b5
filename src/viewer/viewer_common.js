// What forage's viewer pages (forage watch, forage watch --world) share: errors shown on the
// page, the floats of a base64 string, a three.js view in ODE's frame (z up) with orbit
// controls, lights and a resize handler, and real-time playback. forage inlines this file into
// each page.
window.addEventListener('error', function (e) {
  document.getElementById('errors').textContent += (e.message || String(e)) + '\n';
});
var ForageViewer = {
  decodeFloats: function (base64) {
    var bytes = atob(base64), buffer = new ArrayBuffer(bytes.length), view = new Uint8Array(buffer);
    for (var i = 0; i < bytes.length; ++i) view[i] = bytes.charCodeAt(i);
    return new Float32Array(buffer);  // little-endian float32, as every browser in use reads it
  },
  // The renderer in #view, a scene, a camera seeing up to `far` metres, its controls.
  start: function (far) {
    var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setSize(window.innerWidth, window.innerHeight);
    document.getElementById('view').appendChild(renderer.domElement);
    var scene = new THREE.Scene();
    scene.background = new THREE.Color(0x9fb8cc);
    var camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, 0.05, far);
    camera.up.set(0, 0, 1);
    var controls = new THREE.OrbitControls(camera, renderer.domElement);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x556655, 0.75));
    var sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.set(5, -8, 12);
    scene.add(sun);
    window.addEventListener('resize', function () {
      camera.aspect = window.innerWidth / window.innerHeight;
      camera.updateProjectionMatrix();
      renderer.setSize(window.innerWidth, window.innerHeight);
    });
    return { renderer: renderer, scene: scene, camera: camera, controls: controls };
  },
  // Plays the frames in real time at the #speed chosen, `frameSeconds` of simulated time each,
  // from the last back to the first; #play pauses and plays, and a URL whose hash holds
  // 'paused' starts paused (the browser tests). `frames()` counts the frames, `current()` is the
  // one shown, `show(k)` shows frame k.
  play: function (view, frameSeconds, frames, current, show) {
    var playing = location.hash.indexOf('paused') < 0, lastTime = null, carry = 0;
    var button = document.getElementById('play'), speed = document.getElementById('speed');
    button.textContent = playing ? 'Pause' : 'Play';
    button.addEventListener('click', function () {
      playing = !playing;
      button.textContent = playing ? 'Pause' : 'Play';
    });
    function tick(now) {
      if (lastTime !== null && playing) {
        carry += (now - lastTime) / 1000 * Number(speed.value) / frameSeconds;
        var whole = Math.floor(carry);
        if (whole > 0) {
          carry -= whole;
          var next = current() + whole;
          show(next >= frames() ? 0 : next);
        }
      }
      lastTime = now;
      view.renderer.render(view.scene, view.camera);
      requestAnimationFrame(tick);
    }
    requestAnimationFrame(tick);
  }
};
