// The operator's console: talks to atomplan serve's JSON API and follows its
// events (Server-Sent Events). No build step.
"use strict";
const $ = (id) => document.getElementById(id);
let question = null;   // the robot's pending question, if any
let running = false;

function say(who, text, cls) {
  const li = document.createElement("li");
  li.className = who + (cls ? " " + cls : "");
  li.textContent = text;
  $("conversation").appendChild(li);
  li.scrollIntoView({block: "nearest"});
}
function factText(f) { return f[0] + "(" + f.slice(1).join(", ") + ")"; }
function showList(id, facts) {
  const ul = $(id);
  ul.replaceChildren(...facts.map((f) => { const li = document.createElement("li"); li.textContent = factText(f); return li; }));
}
function refreshPictures() {
  const t = Date.now();
  $("camera").src = "api/camera.png?t=" + t;
  const side = $("sideview");
  side.src = "api/side_view.png?t=" + t;
  side.onerror = () => { side.removeAttribute("src"); side.alt = "Not a world of stacks yet: tell me where things are."; };
  fetch("api/camera").then((r) => r.json()).then((c) => {
    $("seen").textContent = "I see: " + c.report.join("; ");
    // Each tag outlined and named, in the image's proportions.
    $("tags").replaceChildren(...c.tags.map((t) => {
      const box = document.createElement("div");
      box.className = "tag";
      box.style.left = (100 * t.x / c.width) + "%";
      box.style.top = (100 * t.y / c.height) + "%";
      box.style.width = box.style.height = (100 * Math.max(t.size, 12) / c.width) + "%";
      box.style.height = (100 * Math.max(t.size, 12) / c.height) + "%";
      const label = document.createElement("span");
      label.textContent = t.name || ("tag " + t.id);
      box.appendChild(label);
      box.title = label.textContent;
      return box;
    }));
  });
}
async function post(path, body) {
  const r = await fetch("api/" + path, {method: "POST", headers: {"Content-Type": "application/json"}, body: JSON.stringify(body || {})});
  let j = {};
  try { j = await r.json(); } catch (e) { j = {error: "the server said " + r.status}; }
  return {status: r.status, ok: r.ok, body: j};
}
function setRunning(r) {
  running = r;
  $("cancel").disabled = !r;
  $("execute").disabled = r;
  $("plan").disabled = r;
}
function showSteps(steps) {
  $("steps").replaceChildren(...steps.map((s) => { const li = document.createElement("li"); li.textContent = s.english ? s.english + "  (" + s.action + " " + s.args.join(" ") + ")" : s.action + " " + s.args.join(" "); li.dataset.step = s.action + " " + s.args.join(" "); return li; }));
}

$("say").addEventListener("submit", async (ev) => {
  ev.preventDefault();
  const text = $("sentence").value.trim();
  if (!text) return;
  $("sentence").value = "";
  say("operator", text);
  if (question !== null) {                       // an answer to the robot's question
    clearQuestion();
    const r = await post("answer", {answer: text});
    if (r.ok) return;
    // The question was answered elsewhere, or the run ended: the text is a sentence, not a lost answer.
    if (r.status !== 409) { say("robot", r.body.error, "error"); return; }
  }
  const path = /\?\s*$/.test(text) ? "ask" : "tell";
  const r = await post(path, path === "ask" ? {question: text} : {sentence: text});
  if (path === "ask") say("robot", r.ok ? r.body.answer : r.body.error, r.ok ? "" : "error");
  else (r.body.replies && r.body.replies.length ? r.body.replies : [r.body.error]).forEach((t) => say("robot", t, r.ok ? "" : "error"));
});
$("plan").addEventListener("click", async () => {
  const r = await post("plan", {});
  if (r.ok) {
    showSteps(r.body.steps);
    say("robot", "My plan has " + r.body.steps.length + " steps" + (r.body.from_memory ? " (I remembered it)" : "") + ".");
  } else {
    say("robot", "I have no plan: " + (r.body.reasons || []).concat(r.body.error ? [r.body.error] : []).join("; "), "error");
  }
});
$("execute").addEventListener("click", async () => {
  const r = await post("execute", {});
  if (!r.ok) say("robot", r.body.error, "error");
});
$("cancel").addEventListener("click", () => post("cancel", {}));
$("undo").addEventListener("click", async () => {
  const r = await post("undo", {});
  say("robot", r.ok ? "Undone." : r.body.error, r.ok ? "" : "error");
});
$("reset").addEventListener("click", async () => {
  await post("reset", {});
  say("robot", "I have forgotten every fact and the goal.");
  $("steps").replaceChildren();
});

function runLine(text, cls) {
  const li = document.createElement("li");
  li.textContent = text;
  if (cls) li.className = cls;
  $("run").appendChild(li);
  li.scrollIntoView({block: "nearest"});
}
let stepsDone = [];
// The camera's frames of the run (the start, then after each step), with the steps under them.
async function showStoryboard() {
  const n = (await (await fetch("api/frames")).json()).count;
  const t = Date.now();
  const figures = [];
  for (let i = 0; i < n; i++) {
    const fig = document.createElement("figure");
    const img = document.createElement("img");
    img.src = "api/frames/" + i + ".png?t=" + t;
    const step = i === 0 ? {text: "the start", ok: true} : stepsDone[i - 1] || {text: "", ok: true};
    img.alt = "The camera after " + step.text;
    const cap = document.createElement("figcaption");
    cap.textContent = i + ". " + step.text + (step.ok ? "" : " (failed)");
    if (!step.ok) fig.className = "failed";
    fig.append(img, cap);
    figures.push(fig);
  }
  $("storyboard").replaceChildren(...figures);
}
function clearQuestion() {
  question = null;
  $("sentence-label").textContent = "Say something to the robot";
}
// Each event comes with its kind in the stream's `event:` field.
const source = new EventSource("api/events");
const onEvent = (m) => {
  const e = JSON.parse(m.data);
  switch (e.event) {
    case "belief": showList("facts", e.facts); showList("goal", e.goal); refreshPictures(); break;
    case "plan": showSteps(e.steps); break;
    case "run-start":
      setRunning(true); $("run").replaceChildren(); $("storyboard").replaceChildren(); stepsDone = [];
      $("outcome").textContent = "Executing...";
      break;
    case "answer": clearQuestion(); break;        // answered here or in another page
    case "run-end":
      setRunning(false);
      clearQuestion();
      $("outcome").textContent = e.reached ? "The goal was reached (" + e.steps + " steps, " + e.replans + " replans)." : "The goal was not reached: " + e.why;
      say("robot", $("outcome").textContent);
      refreshPictures();
      showStoryboard();
      break;
    case "question":
      question = e.text;
      say("robot", e.text, "question");
      $("sentence-label").textContent = "Answer the robot: " + e.text;
      $("sentence").focus();
      break;
    case "camera": runLine("camera: " + e.text); break;
    case "robot": runLine(e.text); if (/^I/.test(e.text) && !/^I remember/.test(e.text)) say("robot", e.text); break;
    case "replan": runLine(e.text, "replan"); break;
    case "step-start": runLine("▶ " + e.text); break;
    case "step-end": {
      runLine((e.ok ? "✓ " : "✗ ") + e.text, e.ok ? "" : "replan");
      stepsDone.push({text: e.step ? e.step.action + " " + e.step.args.join(" ") : e.text, ok: e.ok});
      const key = e.step ? e.step.action + " " + e.step.args.join(" ") : "";
      const li = [...$("steps").children].find((x) => x.dataset.step === key && !x.classList.contains("done"));
      if (li) li.classList.add(e.ok ? "done" : "failed");
      refreshPictures();
      break;
    }
  }
};
["belief", "told", "plan", "run-start", "camera", "robot", "question", "answer", "step-start", "step-end", "replan",
 "run-end"].forEach((kind) => source.addEventListener(kind, onEvent));
fetch("api/belief").then((r) => r.json()).then((b) => {
  showList("facts", b.facts); showList("goal", b.goal); setRunning(b.running);
  if (b.question) { question = b.question; say("robot", b.question, "question"); }
  refreshPictures();
});
