'use strict';
// End-to-end tests of the teaching layer in the release bundle: two lessons driven through
// set() the way a learner moves the sliders (the live check turns goal_met true the right
// way and not the wrong way), a whole crew quiz with a fixed seed answered right and answered
// wrong (score and revealed states checked against the quiz's own report of the classifier),
// and the driller's view hiding and revealing the downhole views.

const { test } = require('node:test');
const assert = require('node:assert/strict');
const h = require('./helpers');

const TEST_TIMEOUT_MS = 600_000;
const session = h.sharedSession(require('node:test').before, require('node:test').after);

/** Open the app at `query` and wait for it to run. */
async function open(label, query, problems = []) {
  const opened = await h.openPage(session.browser.context, session.srv.url + query, label, problems);
  await h.waitForRunningApp(opened);
  return opened;
}

const call = (page, name, ...args) =>
  page.evaluate(([n, a]) => window.downhole[n](...a), [name, args]);
const json = async (page, name, ...args) => JSON.parse(await call(page, name, ...args));

/** Wait until `pred(lesson_status())` or the simulated time passes `until_t`; returns the last status. */
async function lessonUntil(page, pred, untilT) {
  for (;;) {
    const l = await json(page, 'lesson_status');
    const s = await h.status(page);
    if (pred(l) || s.t >= untilT) return { lesson: l, t: s.t };
    await page.waitForTimeout(250);
  }
}

/** Take lesson `id`: start it, predict, then for each step apply `moves[k]` (set() calls) and
 * wait up to `budget_s` of simulated time for the step. Returns the final lesson status. */
async function takeLesson(page, id, moves, budgetS) {
  assert.equal(await call(page, 'lesson_start', id), null);
  await h.waitForStatus(page, async () => (await json(page, 'lesson_status'))?.id === id, `lesson ${id} started`);
  assert.equal(await call(page, 'lesson_answer', 0), null);
  let l;
  for (const [k, move] of moves.entries()) {
    for (const [name, value] of move) assert.equal(await call(page, 'set', name, value), null);
    const t0 = (await h.status(page)).t;
    ({ lesson: l } = await lessonUntil(page, (x) => x.waiting || x.goal_met || x.step > k, t0 + budgetS));
    if (l.waiting) assert.equal(await call(page, 'lesson_next'), null);
    if (!(l.waiting || l.goal_met || l.step > k)) break;
  }
  return json(page, 'lesson_status');
}

test('two lessons: the sliders the right way meet the goal, the wrong way do not', { timeout: TEST_TIMEOUT_MS }, async () => {
  const problems = [];
  const { page } = await open('lessons', '', problems);
  assert.equal(await call(page, 'speed', 5), null);
  const list = await json(page, 'lessons');
  assert.ok(list.length >= 6 && list.some((l) => l.id === 'low_side'), JSON.stringify(list));

  // Why the collar lies on the low side: raise the inclination, then lower it past lift-off.
  let l = await takeLesson(page, 'low_side', [[['alpha_deg', 60]], [['alpha_deg', 10]]], 20);
  assert.equal(l.goal_met, true, `low_side the right way: ${JSON.stringify(l)}`);
  assert.ok(l.explained.length === 2 && /\d/.test(l.explained[0]), 'the explanations quote numbers');
  l = await takeLesson(page, 'low_side', [[['alpha_deg', 40]]], 12);
  assert.equal(l.goal_met, false, `40 deg is not 60: ${JSON.stringify(l)}`);
  assert.equal(l.step, 0);

  // Tumbling: lower the inclination to about 30 deg.
  l = await takeLesson(page, 'tumbling', [[['alpha_deg', 30]]], 25);
  assert.equal(l.goal_met, true, `tumbling the right way: ${JSON.stringify(l)}`);
  l = await takeLesson(page, 'tumbling', [[['alpha_deg', 60]]], 15);
  assert.equal(l.goal_met, false, `60 deg does not tumble: ${JSON.stringify(l)}`);
  const done = (await json(page, 'lessons')).filter((x) => x.done).map((x) => x.id).sort();
  assert.deepEqual(done, ['low_side', 'tumbling'], 'progress lists the lessons met');
  assert.match(await call(page, 'lesson_start', 'flying'), /lesson 'flying' is not one of .*low_side/);
  assert.deepEqual(problems, []);
  await page.close();
});

test("the driller's view hides the downhole views and reveals them", { timeout: TEST_TIMEOUT_MS }, async () => {
  const problems = [];
  const { page } = await open('driller', '?view=driller', problems);
  let s = await h.status(page);
  assert.equal(s.view, 'driller');
  assert.equal(s.revealed, false, 'the rig floor does not see downhole');
  const hidden = await h.screenshot(page, 'driller-hidden');
  assert.equal(await call(page, 'reveal', true), null);
  s = await h.waitForStatus(page, (x) => x.revealed, 'revealed');
  const shown = await h.screenshot(page, 'driller-revealed');
  assert.ok(h.changedFraction(hidden.png, shown.png) > 0.05, 'the screen changed when revealed');
  assert.equal(await call(page, 'reveal', false), null);
  await h.waitForStatus(page, (x) => !x.revealed, 'hidden again');
  assert.match(await call(page, 'view', 'cockpit'), /'cockpit' is not one of lab, driller/);
  assert.equal(await call(page, 'view', 'lab'), null);
  s = await h.waitForStatus(page, (x) => x.view === 'lab', 'lab view');
  assert.equal(s.revealed, true, 'the lab view shows everything');
  assert.deepEqual(problems, []);
  await page.close();
});

/** Poll `fn()` (async) until it returns a truthy value; returns it, or throws naming `what`. */
async function until(page, fn, what, timeoutMs = 300_000) {
  const deadline = Date.now() + timeoutMs;
  let last;
  while (Date.now() < deadline) {
    last = await fn();
    if (last) return last;
    await page.waitForTimeout(250);
  }
  throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}`);
}

/** The documented dysfunction rule (docs/MODEL-NOTES.md, "The dysfunction rule") on the two
 * states status() reports: the test's own oracle, to answer "right". */
function dysfunction(lateral, torsional) {
  if (lateral === 'backward whirl') return 'backward_whirl';
  if (lateral === 'forward whirl') return 'forward_whirl';
  if (torsional === 'bit stick-slip') return 'stick_slip';
  if (torsional === 'torsional oscillation') return 'torsional_oscillation';
  if (lateral === 'tumbling') return 'tumbling';
  return 'none';
}

const PLAYBOOK_FIRST = {
  none: 'keep_drilling', stick_slip: 'raise_rpm', torsional_oscillation: 'soft_torque',
  forward_whirl: 'reduce_rpm', backward_whirl: 'off_bottom_restart', tumbling: 'reduce_rpm',
};

/** Run a whole quiz of `seed`, answering each question with `pick(found)` where `found` is
 * the rule on status()'s states at the decision; returns { final, expected }. */
async function takeQuiz(page, seed, pick) {
  assert.equal(await call(page, 'quiz_start', seed), null);
  await until(page, async () => (await json(page, 'quiz_status'))?.seed === seed, 'the quiz started');
  assert.equal(await call(page, 'speed', 5), null);
  const expected = [];
  for (let k = 0; ; k++) {
    const q = await until(page, async () => {
      const x = await json(page, 'quiz_status');
      return x.stage === 'answering' && x.answers.length === k ? x : false;
    }, `question ${k + 1} at its decision`);
    assert.equal(q.question, k + 1);
    const s = await h.status(page);
    assert.ok(Math.abs(s.t - q.decision_s) < 0.01, `stopped at the decision: t = ${s.t}`);
    assert.equal(q.revealed, false, 'hidden until the verdict');
    assert.equal(s.revealed, false, 'status(): hidden until the verdict');
    assert.equal(s.view, 'driller');
    const found = dysfunction(s.lateral_state, s.torsional_state);
    expected.push(found);
    const [state, action] = pick(found);
    assert.equal(await call(page, 'quiz_answer', state, action), null);
    assert.match(await call(page, 'quiz_answer', state, action), /not 'answering'/, 'one answer per question');
    const v = await until(page, async () => {
      const x = await json(page, 'quiz_status');
      return x.stage === 'verdict' ? x : false;
    }, `the verdict of question ${k + 1}`);
    assert.equal(v.revealed, true, 'the verdict reveals the downhole');
    assert.equal((await h.status(page)).revealed, true);
    assert.ok(Math.abs((await h.status(page)).t - v.verdict_s) < 0.01);
    assert.equal(v.answers[k].found, found, `the quiz scored question ${k + 1} on the classifier's state`);
    assert.equal(await call(page, 'quiz_next'), null);
    if (k + 1 === v.questions) {
      const final = await until(page, async () => {
        const x = await json(page, 'quiz_status');
        return x.stage === 'finished' ? x : false;
      }, 'the end of the quiz');
      return { final, expected };
    }
  }
}

test('a whole quiz with a fixed seed, answered right and answered wrong', { timeout: 2 * TEST_TIMEOUT_MS }, async () => {
  const problems = [];
  const { page } = await open('quiz', '', problems);
  const seed = 12; // five questions without the backward-whirl case (dt 2e-5: slow here)
  // Right: the classifier's dysfunction and the playbook's first answer.
  const right = await takeQuiz(page, seed, (found) => [found, PLAYBOOK_FIRST[found]]);
  const worked = right.final.answers.filter((a) => a.action_worked).length;
  assert.ok(right.final.answers.every((a) => a.named_right), JSON.stringify(right.final.answers));
  assert.equal(right.final.score, 5 + worked, `score ${right.final.score}: 5 names + ${worked} cures`);
  assert.equal(right.final.max_score, 10);
  // The same seed again gives the same questions (the classifier finds the same states).
  // Wrong: a name that is not the classifier's, and change nothing.
  const wrong = await takeQuiz(page, seed, (found) => [found === 'none' ? 'stick_slip' : 'none', 'keep_drilling']);
  assert.deepEqual(wrong.expected, right.expected, 'same seed, same questions');
  assert.ok(wrong.final.answers.every((a) => !a.named_right));
  for (const a of wrong.final.answers) {
    assert.equal(a.action_worked, a.found === 'none', `changing nothing cures nothing: ${JSON.stringify(a)}`);
  }
  const cures = wrong.final.answers.filter((a) => a.action_worked).length;
  assert.equal(wrong.final.score, cures);
  console.log(`quiz ${seed}: questions ${JSON.stringify(right.expected)}; right ${right.final.score}/10, wrong ${wrong.final.score}/10`);
  assert.match(await call(page, 'quiz_answer', 'stick_slip', 'raise_rpm'), /no question|not 'answering'/);
  assert.deepEqual(problems, []);
  await page.close();
});
