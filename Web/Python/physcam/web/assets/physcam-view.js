// The page's side of physcam.web: the frames the server sends, and the
// input of the page (keys, mouse, wheel, touch, a 3D mouse through WebHID,
// a gamepad) sent to the server with the browser's timestamps.
//
// Every event goes to the server as a short list (physcam/web/messages.py
// says which), in batches through trame.trigger("physcam_input"). Keys and
// buttons go at once; pointer moves at most once an animation frame (the
// newest). The view is the element #physcam-view: keys count while it has
// the focus (a click gives it), so typing elsewhere in the page flies nothing.
//
// Tests stand in for the devices: window.physcamHid (in place of
// navigator.hid) and window.physcamGamepads (in place of
// navigator.getGamepads), set before the page loads.
(function () {
  "use strict";

  const FRAME_TOPIC = "physcam.frame";
  const MAX_BATCH = 256;
  // The 3D mice of 3Dconnexion (new and old vendor ids).
  const HID_FILTERS = [{ vendorId: 0x256f }, { vendorId: 0x046d }];
  const KEYS = /^(Key[A-Z]|Digit[0-9]|Arrow(Left|Right|Up|Down)|Space|Home|F1|Shift(Left|Right))$/;

  // What tests and benchmarks read: frames shown and received, their bytes, when the last one loaded.
  const page = (window.physcamPage = {
    frames: 0,
    received: 0,
    bytes: 0,
    lastFrameAt: 0,
    lastStep: -1,
    sent: 0,
    hidReports: 0,
    subscribed: false,
    error: "",
  });

  let queue = [];
  let pendingMove = null;
  let view = null;
  let image = null;
  let lastUrl = null;

  function trame() {
    return window.trame && window.trame.trigger ? window.trame : null;
  }

  // What is queued goes at once, in order on the one socket (a page not
  // connected yet keeps it until it is).
  function flush() {
    const t = trame();
    if (!t) {
      setTimeout(flush, 100);
      return;
    }
    if (pendingMove) {
      queue.push(pendingMove);
      pendingMove = null;
    }
    while (queue.length) {
      const batch = queue.splice(0, MAX_BATCH);
      page.sent += batch.length;
      t.trigger("physcam_input", [batch]).catch((e) => {
        page.error = String(e && e.message ? e.message : e);
      });
    }
  }

  function send(event) {
    queue.push(event);
    flush();
  }

  function sendMove(event) {
    pendingMove = event;
    requestAnimationFrame(flush);
  }

  // --- Frames -------------------------------------------------------------
  function showFrame(args) {
    const message = Array.isArray(args) ? args[0] : args;
    if (!message || !message.image || !image) {
      return;
    }
    const bytes = message.image;
    const blob = new Blob([bytes], { type: "image/jpeg" });
    const url = URL.createObjectURL(blob);
    page.received += 1;
    page.bytes += bytes.byteLength || bytes.length || 0;
    page.pendingStep = message.step;
    page.pendingFrame = message.n;
    image.src = url;
    if (lastUrl) {
      URL.revokeObjectURL(lastUrl);
    }
    lastUrl = url;
  }

  function subscribe() {
    const t = window.trame;
    const session = t && t.client && t.client.getConnection && t.client.getConnection()
      ? t.client.getConnection().getSession()
      : null;
    if (!session) {
      setTimeout(subscribe, 100);
      return;
    }
    session.subscribe(FRAME_TOPIC, showFrame);
    page.subscribed = true;
    // The view's size, and the frame as it is now.
    sendSize();
    send(["frame"]);
    // The page's clock, a few times: the quickest of these messages makes
    // the server's mapping of its times tight before the first key.
    for (let i = 0; i < 5; ++i) {
      setTimeout(() => send(["clock", performance.now()]), 50 * i);
    }
  }

  // --- The view's element ---------------------------------------------------
  function where(e) {
    const r = image.getBoundingClientRect();
    const w = Math.max(1, r.width);
    const h = Math.max(1, r.height);
    return [(e.clientX - r.left) / w, (e.clientY - r.top) / h, w, h];
  }

  const touches = new Map();
  let touchMode = 0; // 0 none, 1 one finger (turn), 2 two fingers (push)

  function midpoint() {
    let x = 0, y = 0;
    for (const p of touches.values()) {
      x += p.clientX;
      y += p.clientY;
    }
    return { clientX: x / touches.size, clientY: y / touches.size };
  }

  function onPointerDown(e) {
    if (e.target && e.target.closest && e.target.closest(".physcam-controls")) {
      return; // the selector and the buttons are not the view
    }
    view.focus();
    e.preventDefault();
    view.setPointerCapture(e.pointerId);
    if (e.pointerType === "touch") {
      touches.set(e.pointerId, e);
      if (touches.size === 1) {
        touchMode = 1;
        send(["pointer", "down", 0, ...where(e), e.timeStamp]);
      } else if (touches.size === 2 && touchMode === 1) {
        send(["pointer", "up", 0, ...where(e), e.timeStamp]);
        touchMode = 2;
        send(["pointer", "down", 2, ...where(midpoint()), e.timeStamp]);
      }
      return;
    }
    send(["pointer", "down", e.button, ...where(e), e.timeStamp]);
  }

  function onPointerMove(e) {
    if (!view.hasPointerCapture(e.pointerId)) {
      return;
    }
    if (e.pointerType === "touch") {
      touches.set(e.pointerId, e);
      const button = touchMode === 2 ? 2 : 0;
      sendMove(["pointer", "move", button, ...where(touchMode === 2 ? midpoint() : e), e.timeStamp]);
      return;
    }
    sendMove(["pointer", "move", e.button < 0 ? 0 : e.button, ...where(e), e.timeStamp]);
  }

  function onPointerUp(e) {
    if (e.pointerType === "touch") {
      if (!touches.has(e.pointerId)) {
        return;
      }
      if (touchMode) {
        const button = touchMode === 2 ? 2 : 0;
        send(["pointer", "up", button, ...where(touchMode === 2 ? midpoint() : e), e.timeStamp]);
        touchMode = 0;
      }
      touches.delete(e.pointerId);
      return;
    }
    send(["pointer", "up", e.button, ...where(e), e.timeStamp]);
  }

  let wheelSum = 0;
  function onWheel(e) {
    e.preventDefault();
    // A notch is 100 pixels (or 3 lines) in Chromium and Firefox; a touchpad's
    // small steps add up to notches.
    wheelSum += e.deltaMode === 1 ? (e.deltaY * 100) / 3 : e.deltaMode === 2 ? e.deltaY * 1000 : e.deltaY;
    const clicks = Math.trunc(wheelSum / 100);
    if (clicks) {
      wheelSum -= clicks * 100;
      send(["wheel", Math.max(-100, Math.min(100, -clicks)), e.timeStamp]);
    }
  }

  function onKey(e) {
    if (!KEYS.test(e.code)) {
      return;
    }
    e.preventDefault();
    if (e.repeat) {
      return; // a hold is its press and its release
    }
    if (e.type === "keydown" && (e.code === "KeyH" || e.code === "F1")) {
      toggleHelp();
    }
    send(["key", e.type === "keydown" ? "down" : "up", e.code, e.shiftKey, e.timeStamp]);
  }

  let sizeTimer = 0;
  function sendSize() {
    if (!view) {
      return;
    }
    const r = view.getBoundingClientRect();
    const w = Math.max(16, Math.min(4096, Math.round(r.width)));
    const h = Math.max(16, Math.min(4096, Math.round(r.height)));
    send(["resize", w, h]);
  }

  function toggleHelp() {
    const help = document.getElementById("physcam-help");
    if (help) {
      help.classList.toggle("physcam-shown");
    }
  }

  // --- A 3D mouse through WebHID --------------------------------------------
  function hex(dataView) {
    let out = "";
    for (let i = 0; i < dataView.byteLength; ++i) {
      out += dataView.getUint8(i).toString(16).padStart(2, "0");
    }
    return out;
  }

  async function openHid() {
    const hid = window.physcamHid || navigator.hid;
    if (!hid) {
      page.error = "this browser has no WebHID (Chromium has it, on localhost or https)";
      say(page.error);
      return;
    }
    try {
      const devices = await hid.requestDevice({ filters: HID_FILTERS });
      const device = devices && devices[0];
      if (!device) {
        say("no 3D mouse chosen");
        return;
      }
      if (!device.opened) {
        await device.open();
      }
      send(["hid-open", device.vendorId, device.productId, String(device.productName || "").slice(0, 128)]);
      device.addEventListener("inputreport", (e) => {
        page.hidReports += 1;
        send(["hid", e.reportId, hex(e.data), e.timeStamp]);
      });
      hid.addEventListener &&
        hid.addEventListener("disconnect", (e) => {
          if (e.device === device) {
            send(["hid-close"]);
          }
        });
    } catch (e) {
      page.error = "the 3D mouse could not be opened: " + (e && e.message ? e.message : e);
      say(page.error);
    }
  }

  function say(text) {
    const line = document.getElementById("physcam-message");
    if (line) {
      line.textContent = text;
    }
  }

  // --- A gamepad, its axes as the keys' -------------------------------------
  // Left stick: A/D and W/S; right stick: the arrows (yaw and pitch);
  // triggers: R/F; shoulder buttons: Q/E. In the camera frame: x right,
  // y up, z back; rotations about the same axes.
  let padSent = "";
  let padRunning = false;
  function pads() {
    const get = window.physcamGamepads || (navigator.getGamepads && navigator.getGamepads.bind(navigator));
    return get ? Array.from(get() || []).filter((p) => p) : [];
  }
  function value(button) {
    return button ? (typeof button === "number" ? button : button.value || 0) : 0;
  }
  function readPad() {
    const list = pads();
    if (!list.length) {
      padRunning = false;
      if (padSent && padSent !== "0,0,0,0,0,0") {
        send(["pad", [0, 0, 0, 0, 0, 0], performance.now()]);
      }
      padSent = "";
      return;
    }
    const p = list[0];
    const a = p.axes || [];
    const b = p.buttons || [];
    const clamp = (v) => Math.max(-1, Math.min(1, Number.isFinite(v) ? v : 0));
    const axes = [
      clamp(a[0] || 0),
      clamp(value(b[7]) - value(b[6])),
      clamp(a[1] || 0),
      clamp(-(a[3] || 0)),
      clamp(-(a[2] || 0)),
      clamp(value(b[4]) - value(b[5])),
    ].map((v) => Math.round(v * 100) / 100);
    const key = axes.join(",");
    if (key !== padSent) {
      padSent = key;
      send(["pad", axes, p.timestamp || performance.now()]);
    }
    requestAnimationFrame(readPad);
  }
  function startPad() {
    if (!padRunning) {
      padRunning = true;
      requestAnimationFrame(readPad);
    }
  }

  // --- Wiring ----------------------------------------------------------------
  function attach() {
    view = document.getElementById("physcam-view");
    image = document.getElementById("physcam-image");
    if (!view || !image) {
      return false;
    }
    image.addEventListener("load", () => {
      page.frames += 1;
      page.lastFrameAt = performance.now();
      if (page.pendingStep !== undefined) {
        page.lastStep = page.pendingStep;
      }
      // Room for the next frame (the server sends a page at most two ahead).
      // Tests hold it back with window.physcamHoldShown.
      if (page.pendingFrame !== undefined && !window.physcamHoldShown) {
        send(["shown", page.pendingFrame]);
      }
    });
    window.physcamShown = () => send(["shown", page.pendingFrame || 0]);
    view.addEventListener("pointerdown", onPointerDown);
    view.addEventListener("pointermove", onPointerMove);
    view.addEventListener("pointerup", onPointerUp);
    view.addEventListener("pointercancel", onPointerUp);
    view.addEventListener("contextmenu", (e) => e.preventDefault());
    view.addEventListener("wheel", onWheel, { passive: false });
    view.addEventListener("keydown", onKey);
    view.addEventListener("keyup", onKey);
    view.addEventListener("blur", (e) => send(["blur", e.timeStamp]));
    new ResizeObserver(() => {
      clearTimeout(sizeTimer);
      sizeTimer = setTimeout(sendSize, 100);
    }).observe(view);
    document.addEventListener("click", (e) => {
      if (e.target && e.target.id === "physcam-hid-button") {
        openHid();
      } else if (e.target && e.target.id === "physcam-help-button") {
        toggleHelp();
      }
    });
    document.addEventListener("change", (e) => {
      if (e.target && e.target.id === "physcam-target") {
        send(["target", String(e.target.value).slice(0, 32)]);
        view.focus();
      }
    });
    window.addEventListener("gamepadconnected", startPad);
    if (window.physcamGamepads) {
      startPad();
    }
    subscribe();
    return true;
  }

  function waitForView() {
    if (attach()) {
      return;
    }
    const watch = new MutationObserver(() => {
      if (attach()) {
        watch.disconnect();
      }
    });
    watch.observe(document.documentElement, { childList: true, subtree: true });
  }

  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", waitForView);
  } else {
    waitForView();
  }
})();
