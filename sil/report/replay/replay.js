/*
 * replay.js - plays a sil_run run back from above (docs/replay.md).
 *
 * Reads the JSON in #replay-data (written by sil/report/replay.c: change
 * both together), decodes the trajectories and state histories, and draws
 * the arena on a canvas. The URL fragment sets where to start:
 *   #t=30          go to simulated time 30 s (paused)
 *   #robot=3       follow robot 3        #speed=100   100x
 *   #play          start playing         #bench=200   time 200 frames
 *   #size=900x600  a canvas of that many CSS pixels, whatever the window
 *   #zoom=3        three times closer (on the followed robot, if any)
 * joined with '&'. #replay-state always holds what the page shows, as JSON.
 */
(function () {
"use strict";

var SHELL_GREEN = "rgb(40,170,60)";
var SHELL_ORANGE = "rgb(255,150,20)";
var FLOOR = "rgb(220,220,220)";
var WALL = "rgb(80,80,80)";
var HOME = "rgb(220,30,30)";
var OBJECT = "rgb(30,80,220)";
var PATH = "rgb(0,0,120)";
/* State colours: distinct, none of them a shell colour. */
var PALETTE = ["#1f77b4", "#9467bd", "#d62728", "#8c564b", "#e377c2",
	"#17becf", "#bcbd22", "#7f7f7f", "#393b79", "#637939", "#843c39",
	"#7b4173", "#3182bd", "#e6550d", "#31a354", "#756bb1", "#636363",
	"#000000"];
var MIN_ROBOT_PX = 4;
var SPEEDS = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000];

var $ = function (id) { return document.getElementById(id); };
var canvas = $("view");
var ctx = canvas.getContext("2d");
var run = null;          /* the decoded data */
var now = 0;             /* simulated time shown, s */
var playing = false;
var speed = 10;
var follow = -1;         /* robot followed, or -1 */
var zoom = 1;            /* 1: the whole arena fits */
var centre = null;       /* world point at the view's centre when zoomed */
/* px = ox + x * scale, py = oy - y * scale */
var view = { ox: 0, oy: 0, scale: 1 };
var lastWall = 0;
var lastStateWrite = -1e9;
var frames = 0;
var bench = null;
var loadMs = 0;          /* decoding the data, ms */
var fps = null;          /* frames a second while playing, last second */
var fpsFrames = 0, fpsStart = 0;

/* ---- Failing clearly ------------------------------------------------- */

function fail(why) {
	var m = $("message");

	m.textContent = "This replay cannot be shown: " + why +
		"\n\nRe-run sil_run with --out to write a new replay.html.";
	m.hidden = false;
	$("controls").style.visibility = "hidden";
	writeState({ status: "error", error: why });
}

function writeState(obj) {
	$("replay-state").textContent = JSON.stringify(obj);
}

/* ---- Decoding ------------------------------------------------------- */

function bytesOf(b64, what) {
	var bin, out, i;

	if (typeof b64 !== "string")
		throw new Error(what + " is missing");
	try {
		bin = atob(b64);
	} catch (e) {
		throw new Error(what + " is not valid base64");
	}
	out = new Uint8Array(bin.length);
	for (i = 0; i < bin.length; i++)
		out[i] = bin.charCodeAt(i);
	return out;
}

/* Varints (7 bits a byte, low first), up to 2^53. */
function Reader(bytes, what) {
	this.b = bytes;
	this.i = 0;
	this.what = what;
}
Reader.prototype.more = function () { return this.i < this.b.length; };
Reader.prototype.varint = function () {
	var v = 0, mul = 1, byte;

	do {
		if (this.i >= this.b.length)
			throw new Error(this.what + " ends in the middle of a number");
		byte = this.b[this.i++];
		v += (byte & 127) * mul;
		mul *= 128;
		if (mul > 9007199254740992)
			throw new Error(this.what + " holds a number too large");
	} while (byte & 128);
	return v;
};
Reader.prototype.signed = function () {
	var u = this.varint();

	return u % 2 ? -(u + 1) / 2 : u / 2;
};
Reader.prototype.end = function () {
	if (this.i !== this.b.length)
		throw new Error(this.what + " has " + (this.b.length - this.i) +
				" bytes too many");
};

function decodeTimes(d) {
	var r = new Reader(bytesOf(d.times, "times"), "times");
	var t = new Float64Array(d.samples), ms = 0, i;

	for (i = 0; i < d.samples; i++) {
		ms += r.varint();
		t[i] = ms / 1000;
	}
	r.end();
	return t;
}

function decodeObject(d) {
	var r = new Reader(bytesOf(d.object, "object path"), "object path");
	var p = new Float32Array(2 * d.samples), x = 0, y = 0, i;

	for (i = 0; i < d.samples; i++) {
		x += r.signed();
		y += r.signed();
		p[2 * i] = x / 1000;
		p[2 * i + 1] = y / 1000;
	}
	r.end();
	return p;
}

/* x, y in m and yaw in radians, unwrapped so that it interpolates. */
function decodePath(b64, n, what, yawUnit) {
	var r = new Reader(bytesOf(b64, what), what);
	var p = new Float32Array(3 * n), x = 0, y = 0, yaw = 0, s = 0, u, k;

	while (r.more()) {
		u = r.varint();
		if (u % 2) {
			k = (u - 1) / 2;
			if (s + k > n)
				throw new Error(what + " has more samples than times");
			for (; k > 0; k--, s++) {
				p[3 * s] = x / 1000;
				p[3 * s + 1] = y / 1000;
				p[3 * s + 2] = yaw * yawUnit;
			}
			continue;
		}
		u /= 2;
		x += u % 2 ? -(u + 1) / 2 : u / 2;
		y += r.signed();
		yaw += r.signed();
		if (s >= n)
			throw new Error(what + " has more samples than times");
		p[3 * s] = x / 1000;
		p[3 * s + 1] = y / 1000;
		p[3 * s + 2] = yaw * yawUnit;
		s++;
	}
	if (s !== n)
		throw new Error(what + " has " + s + " samples, not " + n);
	return p;
}

function decodeEvents(b64, names, what) {
	var r = new Reader(bytesOf(b64, what), what);
	var ev = [], tick = 0, code, cause, e;

	while (r.more()) {
		tick += r.varint();
		code = r.varint();
		cause = r.varint();
		e = { tick: tick, state: Math.floor(code / 4),
		      guide: (code & 2) !== 0, cause: cause - 1 };
		if (e.state >= names.length || e.cause >= names.length)
			throw new Error(what + " names a state that is not listed");
		if (code & 1) {
			e.x = r.signed() / 1000;
			e.y = r.signed() / 1000;
		}
		ev.push(e);
	}
	return ev;
}

function decode(text) {
	var d, i, k, rb, robots = [], trail = [], stateNames = {}, colours = {};
	var order, yawUnit;

	if (text === "@REPLAY_" + "DATA@")
		throw new Error("this is the bare page template; it holds no run");
	if (!text.trim())
		throw new Error("the run's data is empty");
	try {
		d = JSON.parse(text);
	} catch (e) {
		throw new Error("the run's data is broken (" + e.message + ")");
	}
	if (!d || typeof d !== "object")
		throw new Error("the run's data is not an object");
	if (d.format !== 1)
		throw new Error("data format " + d.format + " is not 1; " +
				"this page is older than the run");
	["arena", "home", "walls", "names", "robots"].forEach(function (k) {
		if (!Array.isArray(d[k]))
			throw new Error("the run's data lacks \"" + k + "\"");
	});
	if (!(d.samples > 0))
		throw new Error("the run recorded no samples");
	if (!(d.tick_s > 0))
		throw new Error("the firmware tick is missing");
	yawUnit = 2 * Math.PI / (d.yaw_units_per_turn || 4096);
	for (i = 0; i < d.robots.length; i++) {
		rb = {
			id: i,
			path: decodePath(d.robots[i].path, d.samples,
					 "robot " + i + "'s path", yawUnit),
			events: decodeEvents(d.robots[i].events, d.names,
					     "robot " + i + "'s states")
		};
		for (k = 0; k < rb.events.length; k++) {
			stateNames[rb.events[k].state] = true;
			if (rb.events[k].x !== undefined)
				trail.push({ t: rb.events[k].tick * d.tick_s,
					     x: rb.events[k].x,
					     y: rb.events[k].y, robot: i });
		}
		robots.push(rb);
	}
	trail.sort(function (a, b) { return a.t - b.t || a.robot - b.robot; });
	order = Object.keys(stateNames).map(Number).sort(function (a, b) {
		return d.names[a] < d.names[b] ? -1 : d.names[a] > d.names[b];
	});
	order.forEach(function (s, j) {
		colours[s] = PALETTE[j % PALETTE.length];
	});
	return {
		d: d,
		times: decodeTimes(d),
		object: decodeObject(d),
		robots: robots,
		trail: trail,
		stateOrder: order,
		colours: colours,
		end: 0
	};
}

/* ---- Where everything is at time t ----------------------------------- */

/* The last sample at or before t, and how far towards the next. */
function sampleAt(t) {
	var ts = run.times, lo = 0, hi = ts.length - 1, mid;

	if (t <= ts[0])
		return { i: 0, f: 0 };
	if (t >= ts[hi])
		return { i: hi, f: 0 };
	while (hi - lo > 1) {
		mid = (lo + hi) >> 1;
		if (ts[mid] <= t)
			lo = mid;
		else
			hi = mid;
	}
	return { i: lo, f: (t - ts[lo]) / (ts[lo + 1] - ts[lo]) };
}

function poseAt(rb, s) {
	var p = rb.path, a = 3 * s.i, b = a + 3;

	if (s.f === 0)
		return { x: p[a], y: p[a + 1], yaw: p[a + 2] };
	return { x: p[a] + (p[b] - p[a]) * s.f,
		 y: p[a + 1] + (p[b + 1] - p[a + 1]) * s.f,
		 yaw: p[a + 2] + (p[b + 2] - p[a + 2]) * s.f };
}

function objectAt(s) {
	var p = run.object, a = 2 * s.i, b = a + 2;

	return { x: p[a] + (s.f ? (p[b] - p[a]) * s.f : 0),
		 y: p[a + 1] + (s.f ? (p[b + 1] - p[a + 1]) * s.f : 0) };
}

/* A tick's time, without float dust (897.4, not 897.4000000000001). */
function tickTime(tick) {
	return Math.round(tick * run.d.tick_s * 1e6) / 1e6;
}

function tickAt(t) {
	return Math.floor(t / run.d.tick_s + 1e-6);
}

/* The index of robot rb's event in force at tick, or -1 before the first. */
function eventAt(rb, tick) {
	var ev = rb.events, lo = 0, hi = ev.length - 1, mid;

	if (!ev.length || ev[0].tick > tick)
		return -1;
	while (lo < hi) {
		mid = (lo + hi + 1) >> 1;
		if (ev[mid].tick <= tick)
			lo = mid;
		else
			hi = mid - 1;
	}
	return lo;
}

function wrapYaw(a) {
	a = a % (2 * Math.PI);
	if (a > Math.PI)
		a -= 2 * Math.PI;
	else if (a <= -Math.PI)
		a += 2 * Math.PI;
	return a;
}

/* ---- Drawing --------------------------------------------------------- */

function layout() {
	var d = run.d, dpr = window.devicePixelRatio || 1;
	var w = canvas.clientWidth, h = canvas.clientHeight;
	var margin = 0.15, aw = d.arena[0], ah = d.arena[1], fit, cx, cy;

	canvas.width = Math.max(1, Math.round(w * dpr));
	canvas.height = Math.max(1, Math.round(h * dpr));
	ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
	fit = Math.min(w / (aw + 2 * margin), h / (ah + 2 * margin));
	view.scale = fit * zoom;
	if (zoom === 1 || !centre)
		centre = { x: aw / 2, y: ah / 2 };
	cx = centre.x;
	cy = centre.y;
	view.ox = w / 2 - cx * view.scale;
	view.oy = h / 2 + cy * view.scale;
	view.w = w;
	view.h = h;
}

function px(x) { return view.ox + x * view.scale; }
function py(y) { return view.oy - y * view.scale; }

function drawArena() {
	var d = run.d, s = view.scale, i, b;

	ctx.fillStyle = "#fff";
	ctx.fillRect(0, 0, view.w, view.h);
	ctx.fillStyle = FLOOR;
	ctx.fillRect(px(0), py(d.arena[1]), d.arena[0] * s, d.arena[1] * s);
	ctx.fillStyle = HOME;
	ctx.beginPath();
	ctx.arc(px(d.home[0]), py(d.home[1]), d.home[2] * s, 0, 2 * Math.PI);
	ctx.fill();
	ctx.fillStyle = WALL;
	for (i = 0; i < d.walls.length; i++) {
		b = d.walls[i];
		ctx.save();
		ctx.translate(px(b[0]), py(b[1]));
		ctx.rotate(-b[4]);
		ctx.fillRect(-b[2] * s / 2, -b[3] * s / 2, b[2] * s, b[3] * s);
		ctx.restore();
	}
}

/* The object's path up to sample s, skipping steps under half a pixel. */
function drawObjectPath(s, obj) {
	var p = run.object, i, lx, ly, x, y, minStep = 0.5 / view.scale;

	ctx.strokeStyle = PATH;
	ctx.lineWidth = 1.5;
	ctx.beginPath();
	lx = p[0];
	ly = p[1];
	ctx.moveTo(px(lx), py(ly));
	for (i = 1; i <= s.i; i++) {
		x = p[2 * i];
		y = p[2 * i + 1];
		if (Math.abs(x - lx) + Math.abs(y - ly) < minStep)
			continue;
		ctx.lineTo(px(x), py(y));
		lx = x;
		ly = y;
	}
	ctx.lineTo(px(obj.x), py(obj.y));
	ctx.stroke();
}

/* Where guides took their places: standing ones joined in the order they
 * were placed (the trail), earlier ones as faint rings. */
function drawTrail(t, guideNow) {
	var r = robotPx() + 3, i, g, first = true;

	ctx.lineWidth = 1.5;
	ctx.setLineDash([5, 4]);
	ctx.strokeStyle = "rgb(170,90,0)";
	ctx.beginPath();
	for (i = 0; i < run.trail.length; i++) {
		g = run.trail[i];
		if (g.t > t || !guideNow[g.robot])
			continue;
		if (first)
			ctx.moveTo(px(g.x), py(g.y));
		else
			ctx.lineTo(px(g.x), py(g.y));
		first = false;
	}
	ctx.stroke();
	ctx.setLineDash([]);
	for (i = 0; i < run.trail.length; i++) {
		g = run.trail[i];
		if (g.t > t)
			break;
		ctx.strokeStyle = guideNow[g.robot] ? "rgb(170,90,0)" :
				  "rgba(170,90,0,0.35)";
		ctx.beginPath();
		ctx.arc(px(g.x), py(g.y), r, 0, 2 * Math.PI);
		ctx.stroke();
	}
}

function robotPx() {
	return Math.max(run.d.robot_radius * view.scale, MIN_ROBOT_PX);
}

function drawScaleBar() {
	var steps = [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50], m = steps[0], i;
	var x0 = 12, y0 = view.h - 14;

	for (i = 0; i < steps.length; i++)
		if (steps[i] * view.scale <= view.w / 5)
			m = steps[i];
	ctx.fillStyle = "rgba(255,255,255,0.8)";
	ctx.fillRect(x0 - 6, y0 - 20, m * view.scale + 12, 28);
	ctx.fillStyle = "#000";
	ctx.fillRect(x0, y0, m * view.scale, 3);
	ctx.fillRect(x0, y0 - 5, 1.5, 8);
	ctx.fillRect(x0 + m * view.scale - 1.5, y0 - 5, 1.5, 8);
	ctx.font = "12px 'DejaVu Sans', sans-serif";
	ctx.fillText(m >= 1 ? m + " m" : m * 100 + " cm", x0, y0 - 6);
}

function draw() {
	var t = now, s = sampleAt(t), tick = tickAt(t), obj = objectAt(s);
	var r = robotPx(), list = [], guideNow = [], i, rb, e, pose, st;

	if (follow >= 0 && zoom > 1) {
		pose = poseAt(run.robots[follow], s);
		centre = { x: pose.x, y: pose.y };
		view.ox = view.w / 2 - centre.x * view.scale;
		view.oy = view.h / 2 + centre.y * view.scale;
	}
	drawArena();
	drawObjectPath(s, obj);
	for (i = 0; i < run.robots.length; i++) {
		rb = run.robots[i];
		e = eventAt(rb, tick);
		st = e >= 0 ? rb.events[e] : null;
		pose = poseAt(rb, s);
		guideNow[i] = st ? st.guide : false;
		list.push({ rb: rb, pose: pose, ev: st, evIndex: e });
	}
	drawTrail(t, guideNow);
	if (follow >= 0)
		drawFollowedPath(run.robots[follow], s);
	ctx.fillStyle = OBJECT;
	ctx.beginPath();
	ctx.arc(px(obj.x), py(obj.y), run.d.object_radius * view.scale, 0,
		2 * Math.PI);
	ctx.fill();
	/* Rings first, then shells, then headings: a neighbour's ring never
	 * covers a shell. One path per colour: with hundreds of robots the
	 * number of strokes and fills is what a frame costs. */
	ctx.lineWidth = Math.max(2, r * 0.45);
	batch(list, function (it) {
		return it.ev ? run.colours[it.ev.state] : null;
	}, function (it) {
		var x = px(it.pose.x), y = py(it.pose.y);

		ctx.moveTo(x + r + ctx.lineWidth / 2, y);
		ctx.arc(x, y, r + ctx.lineWidth / 2, 0, 2 * Math.PI);
	}, false);
	batch(list, function (it, i) {
		return guideNow[i] ? SHELL_ORANGE : SHELL_GREEN;
	}, function (it) {
		var x = px(it.pose.x), y = py(it.pose.y);

		ctx.moveTo(x + r, y);
		ctx.arc(x, y, r, 0, 2 * Math.PI);
	}, true);
	ctx.strokeStyle = "rgb(20,20,20)";
	ctx.lineWidth = Math.max(1.2, r * 0.25);
	ctx.beginPath();
	for (i = 0; i < list.length; i++) {
		pose = list[i].pose;
		ctx.moveTo(px(pose.x) + 0.35 * r * Math.cos(pose.yaw),
			   py(pose.y) - 0.35 * r * Math.sin(pose.yaw));
		ctx.lineTo(px(pose.x) + (r + 3) * Math.cos(pose.yaw),
			   py(pose.y) - (r + 3) * Math.sin(pose.yaw));
	}
	ctx.stroke();
	if (r >= 6 || follow >= 0)
		drawLabels(list, r);
	drawScaleBar();
	drawClock(t, tick);
	frames++;
	return list;
}

/* Draw every item of list in one path per colour (key(item) gives it, or
 * null for none), filled or stroked. */
function batch(list, key, shape, fill) {
	var groups = {}, order = [], i, k, g;

	for (i = 0; i < list.length; i++) {
		k = key(list[i], i);
		if (k === null)
			continue;
		if (!groups[k]) {
			groups[k] = [];
			order.push(k);
		}
		groups[k].push(list[i]);
	}
	for (k = 0; k < order.length; k++) {
		g = groups[order[k]];
		ctx.beginPath();
		for (i = 0; i < g.length; i++)
			shape(g[i]);
		if (fill) {
			ctx.fillStyle = order[k];
			ctx.fill();
		} else {
			ctx.strokeStyle = order[k];
			ctx.stroke();
		}
	}
}

function drawFollowedPath(rb, s) {
	var i, from = Math.max(0, s.i - 240), p = rb.path;

	ctx.strokeStyle = "rgba(0,0,0,0.45)";
	ctx.lineWidth = 1;
	ctx.beginPath();
	ctx.moveTo(px(p[3 * from]), py(p[3 * from + 1]));
	for (i = from + 1; i <= s.i; i++)
		ctx.lineTo(px(p[3 * i]), py(p[3 * i + 1]));
	ctx.stroke();
	ctx.strokeStyle = "#000";
	ctx.lineWidth = 2;
	ctx.beginPath();
	ctx.arc(px(poseAt(rb, s).x), py(poseAt(rb, s).y), robotPx() + 7, 0,
		2 * Math.PI);
	ctx.stroke();
}

function drawLabels(list, r) {
	var i;

	ctx.font = "11px 'DejaVu Sans', sans-serif";
	ctx.fillStyle = "#000";
	for (i = 0; i < list.length; i++) {
		if (r < 6 && list[i].rb.id !== follow)
			continue;
		ctx.fillText(String(list[i].rb.id), px(list[i].pose.x) + r + 4,
			     py(list[i].pose.y) - r - 2);
	}
}

function clockText(t) {
	var h = Math.floor(t / 3600), m = Math.floor(t / 60) % 60;
	var s = (t % 60).toFixed(2);

	return (h ? h + ":" + (m < 10 ? "0" : "") : "") + m + ":" +
	       (s < 10 ? "0" : "") + s;
}

function drawClock(t, tick) {
	var text = "t = " + t.toFixed(2) + " s  (" + clockText(t) + ")";

	ctx.font = "bold 14px 'DejaVu Sans', sans-serif";
	ctx.fillStyle = "rgba(255,255,255,0.8)";
	ctx.fillRect(view.w - 240, 6, 234, 22);
	ctx.fillStyle = "#000";
	ctx.fillText(text, view.w - 234, 22);
	$("clock").textContent = text + "   tick " + tick + " / " +
		tickAt(run.end) + "   " + speed + "x" +
		(playing && fps !== null ? "   " + fps.toFixed(0) + " fps" : "");
}

/* ---- Side panel and the page's state --------------------------------- */

function showLegend(list) {
	var counts = {}, html = [], i, s, nGuide = 0;

	for (i = 0; i < list.length; i++) {
		if (list[i].ev) {
			s = list[i].ev.state;
			counts[s] = (counts[s] || 0) + 1;
			nGuide += list[i].ev.guide ? 1 : 0;
		}
	}
	html.push(row(SHELL_GREEN, "shell green: pusher, searcher",
		      list.length - nGuide));
	html.push(row(SHELL_ORANGE, "shell orange: guide", nGuide));
	html.push(row(OBJECT, "object (line: its path)", ""));
	html.push(row(HOME, "Home", ""));
	html.push("<div style='margin:6px 0 2px'>ring: firmware state</div>");
	for (i = 0; i < run.stateOrder.length; i++) {
		s = run.stateOrder[i];
		html.push(row(run.colours[s], run.d.names[s], counts[s] || 0));
	}
	$("legend").innerHTML = html.join("");
}

function esc(s) {
	return String(s).replace(/&/g, "&amp;").replace(/</g, "&lt;");
}

function row(colour, label, count) {
	return "<div class='legend-row'><span class='swatch' style='background:" +
	       colour + "'></span>" + esc(label) +
	       (count !== "" ? " <span class='legend-count'>(" + count +
		")</span>" : "") + "</div>";
}

function showRobot(list) {
	var rb, e, ev, i, html = [], t0, from, n = run.d.names;

	if (follow < 0) {
		$("robot").textContent = "Click a robot to follow it.";
		$("history").innerHTML = "";
		return;
	}
	rb = run.robots[follow];
	e = list[follow].evIndex;
	ev = e >= 0 ? rb.events[e] : null;
	$("robot").innerHTML = "<b>robot " + follow + "</b> at (" +
		list[follow].pose.x.toFixed(3) + ", " +
		list[follow].pose.y.toFixed(3) + ") m, heading " +
		(wrapYaw(list[follow].pose.yaw) * 180 / Math.PI).toFixed(0) +
		"&deg;<br>" + (ev ? esc(n[ev.state]) + " since " +
		(ev.tick * run.d.tick_s).toFixed(2) + " s (for " +
		(now - ev.tick * run.d.tick_s).toFixed(2) + " s)" : "no state yet");
	html.push("<table><tr><td>since</td><td>state</td><td>by</td></tr>");
	from = Math.max(0, e - 60);
	for (i = e; i >= from; i--) {
		ev = rb.events[i];
		t0 = ev.tick * run.d.tick_s;
		html.push("<tr" + (i === e ? " class='now'" : "") + "><td>" +
			  t0.toFixed(2) + "</td><td>" + esc(n[ev.state]) +
			  (ev.guide ? " &#9679;" : "") + "</td><td>" +
			  (ev.cause >= 0 ? esc(n[ev.cause]) :
			   i === 0 ? "start" : "shell colour") + "</td></tr>");
	}
	if (from > 0)
		html.push("<tr><td colspan=3>&hellip; " + from +
			  " earlier</td></tr>");
	html.push("</table>");
	$("history").innerHTML = html.join("");
}

function publishState(list) {
	var n = run.d.names, obj = objectAt(sampleAt(now)), rect;

	rect = canvas.getBoundingClientRect();
	writeState({
		status: "ready",
		t: now,
		tick: tickAt(now),
		end: run.end,
		playing: playing,
		speed: speed,
		follow: follow,
		view: { left: rect.left + view.ox, top: rect.top + view.oy,
			scale: view.scale, robot_px: robotPx() },
		object: { x: obj.x, y: obj.y },
		robots: list.map(function (it) {
			return { id: it.rb.id, x: it.pose.x, y: it.pose.y,
				 yaw: wrapYaw(it.pose.yaw),
				 state: it.ev ? n[it.ev.state] : null,
				 guide: it.ev ? it.ev.guide : false,
				 since: it.ev ? tickTime(it.ev.tick) : null,
				 by: it.ev && it.ev.cause >= 0 ?
				     n[it.ev.cause] : null };
		}),
		load_ms: +loadMs.toFixed(1),
		fps: fps === null ? null : +fps.toFixed(1),
		bench: bench
	});
}

/* Redraw and refresh the panels; the panels and the state at most 4 times
 * a second while playing (they cost more than the canvas). */
function render(force) {
	var list = draw(), wall = performance.now();

	if (force || !playing || wall - lastStateWrite > 250) {
		lastStateWrite = wall;
		showLegend(list);
		showRobot(list);
		$("slider").value = String(tickAt(now));
		publishState(list);
	}
}

/* ---- Controls -------------------------------------------------------- */

function seek(t) {
	now = Math.min(Math.max(t, 0), run.end);
	render(true);
}

function setPlaying(on) {
	playing = on && now < run.end;
	$("play").innerHTML = playing ? "&#10074;&#10074; pause" :
				       "&#9654; play";
	lastWall = performance.now();
	fpsStart = 0;
	fpsFrames = 0;
	if (!playing)
		fps = null;
	if (playing)
		requestAnimationFrame(frame);
	render(true);
}

function frame(wall) {
	if (!playing)
		return;
	now = Math.min(now + Math.max(0, wall - lastWall) / 1000 * speed,
		       run.end);
	lastWall = wall;
	fpsFrames++;
	if (wall - fpsStart >= 1000) {
		fps = fpsStart ? fpsFrames * 1000 / (wall - fpsStart) : null;
		fpsFrames = 0;
		fpsStart = wall;
	}
	if (now >= run.end) {
		setPlaying(false);
		return;
	}
	render(false);
	requestAnimationFrame(frame);
}

function setSpeed(v) {
	if (SPEEDS.indexOf(v) < 0)
		return;
	speed = v;
	$("speed").value = String(v);
}

function pick(ev) {
	var rect = canvas.getBoundingClientRect(), s = sampleAt(now);
	var mx = ev.clientX - rect.left, my = ev.clientY - rect.top;
	var best = -1, bestD = Math.pow(robotPx() * 2.5, 2), i, p, d;

	for (i = 0; i < run.robots.length; i++) {
		p = poseAt(run.robots[i], s);
		d = Math.pow(px(p.x) - mx, 2) + Math.pow(py(p.y) - my, 2);
		if (d < bestD) {
			bestD = d;
			best = i;
		}
	}
	follow = best;
	if (best >= 0 && zoom === 1)
		zoom = Math.max(1, Math.min(4, 40 / robotPx()));
	layout();
	render(true);
}

function applyFragment() {
	var parts = location.hash.replace(/^#/, "").split("&"), i, kv, t = null;
	var play = false, benchFrames = 0;

	for (i = 0; i < parts.length; i++) {
		kv = parts[i].split("=");
		if (kv[0] === "t")
			t = parseFloat(kv[1]);
		else if (kv[0] === "robot")
			follow = Math.min(parseInt(kv[1], 10),
					  run.robots.length - 1);
		else if (kv[0] === "speed")
			setSpeed(parseFloat(kv[1]));
		else if (kv[0] === "play")
			play = true;
		else if (kv[0] === "bench")
			benchFrames = parseInt(kv[1], 10) || 100;
		else if (kv[0] === "zoom")
			zoom = Math.min(50, Math.max(1, parseFloat(kv[1]) || 1));
		else if (kv[0] === "size")
			fixSize(kv[1]);
	}
	if (!(follow >= 0))
		follow = -1;
	layout();
	if (benchFrames)
		runBench(benchFrames);
	if (t !== null && isFinite(t))
		now = Math.min(Math.max(t, 0), run.end);
	setPlaying(play);
}

/* A canvas of a fixed size ("900x600"), so that two loads of the page in
 * windows of any size lay it out alike. */
function fixSize(text) {
	var m = /^(\d+)x(\d+)$/.exec(text || "");

	if (!m)
		return;
	canvas.style.flex = "none";
	canvas.style.width = m[1] + "px";
	canvas.style.height = m[2] + "px";
}

/* Time n frames spread over the whole run, drawn back to back: what one
 * frame costs, hence the frame rate the page can keep (at most the
 * display's). */
function runBench(n) {
	var t0 = performance.now(), i, ms;

	for (i = 0; i < n; i++) {
		now = run.end * i / n;
		draw();
		/* Canvas drawing is deferred: reading a pixel makes the
		 * browser really paint this frame before the next. */
		ctx.getImageData(0, 0, 1, 1);
	}
	ms = (performance.now() - t0) / n;
	bench = { frames: n, ms_per_frame: +ms.toFixed(3),
		  fps: +(1000 / ms).toFixed(1), width: view.w,
		  height: view.h };
}

function wire() {
	$("play").onclick = function () { setPlaying(!playing); };
	$("back").onclick = function () {
		setPlaying(false);
		seek((tickAt(now) - 1) * run.d.tick_s);
	};
	$("fwd").onclick = function () {
		setPlaying(false);
		seek((tickAt(now) + 1) * run.d.tick_s);
	};
	$("speed").onchange = function () { setSpeed(+this.value); };
	$("slider").max = String(tickAt(run.end));
	$("slider").oninput = function () {
		seek(+this.value * run.d.tick_s);
	};
	$("fit").onclick = function () {
		zoom = 1;
		follow = -1;
		layout();
		render(true);
	};
	canvas.onclick = pick;
	canvas.onwheel = function (ev) {
		ev.preventDefault();
		zoom = Math.min(50, Math.max(1, zoom * (ev.deltaY < 0 ? 1.25 :
							 0.8)));
		layout();
		render(true);
	};
	window.onresize = function () { layout(); render(true); };
	window.onhashchange = applyFragment;
	document.onkeydown = function (ev) {
		if (ev.target.tagName === "INPUT" && ev.target.type !== "range")
			return;
		if (ev.key === " ") {
			ev.preventDefault();
			setPlaying(!playing);
		} else if (ev.key === "ArrowRight") {
			ev.preventDefault();
			$("fwd").onclick();
		} else if (ev.key === "ArrowLeft") {
			ev.preventDefault();
			$("back").onclick();
		}
	};
}

function start() {
	var el = $("replay-data"), d, t0 = performance.now();

	if (!el) {
		fail("the page has no run data block");
		return;
	}
	try {
		run = decode(el.textContent);
	} catch (e) {
		run = null;
		fail(e.message);
		return;
	}
	loadMs = performance.now() - t0;
	d = run.d;
	run.end = Math.max(run.times[run.times.length - 1], d.sim_time_s || 0);
	document.title = d.scenario + " seed " + d.seed + " - sil_run replay";
	$("title").textContent = d.scenario + ", seed " + d.seed + ", " +
		d.robots.length + " robots: " + d.outcome +
		(d.time_to_home_s !== null && d.time_to_home_s >= 0 ?
		 " after " + d.time_to_home_s.toFixed(1) + " s" : "") +
		" (run ended at " + d.sim_time_s.toFixed(1) + " s)";
	wire();
	applyFragment();
}

try {
	start();
} catch (e) {
	fail("the page failed: " + e.message);
}
})();
