'use strict';
// End-to-end tests of the teaching layer in the release bundle: two lessons driven through
// set() the way a learner moves the sliders (the live check turns goal_met true the right
// way and not the wrong way), a whole crew quiz with a fixed seed answered right and its first
// two questions answered wrong (the three parts of the score and the revealed states checked
// against the quiz's own report of the classifier; every question starts in steady drilling
// and its procedure's steps all run), and the driller's view hiding and revealing the
// downhole views.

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

/** The lesson's live check follows the run a frame at a time; the page (?test_hooks=1)
 * fast-forwards this much simulated time per frame on top of the clock's (about what one
 * frame steps at speed 5 anyway), so the checks see the same run, only sooner. */
const LESSON_FORWARD_S = 0.5;

/** Wait until `pred(lesson_status())` or the simulated time passes `until_t`; returns the last status. */
async function lessonUntil(page, pred, untilT) {
  for (;;) {
    const l = await json(page, 'lesson_status');
    const s = await h.status(page);
    if (pred(l) || s.t >= untilT) return { lesson: l, t: s.t };
    assert.equal(await call(page, 'test_advance', LESSON_FORWARD_S), null);
    await until(page, async () => (await h.status(page)).t >= s.t + LESSON_FORWARD_S, 'a frame with the fast forward');
  }
}

/** Take lesson `id`: start it, predict, then for each step apply `moves[k]` (set() calls) and
 * wait up to `budget_s` of simulated time for the step. Returns the final lesson status. */
async function takeLesson(page, id, moves, budgetS) {
  assert.equal(await call(page, 'lesson_start', id), null);
  await until(page, async () => {
    const l = await json(page, 'lesson_status');
    return l?.id === id && !l.prediction_given && l.step === 0;
  }, `lesson ${id} started`);
  assert.equal(await call(page, 'lesson_answer', 0), null);
  let l;
  for (const [k, move] of moves.entries()) {
    for (const [name, value] of move) assert.equal(await call(page, 'set', name, value), null);
    const t0 = (await h.status(page)).t;
    const met = (x) => x.goal_met || x.step > k || (x.waiting && x.step === k);
    ({ lesson: l } = await lessonUntil(page, met, t0 + budgetS));
    if (!met(l)) break;
    if (l.waiting) {
      assert.equal(await call(page, 'lesson_next'), null);
      await until(page, async () => !(await json(page, 'lesson_status')).waiting, `lesson ${id} past step ${k + 1}`);
    }
  }
  return json(page, 'lesson_status');
}

test('two lessons: the sliders the right way meet the goal, the wrong way do not', { timeout: TEST_TIMEOUT_MS }, async () => {
  const problems = [];
  const { page } = await open('lessons', '?test_hooks=1', problems);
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
  if (torsional === 'bit stick-slip') return 'stick_slip';
  if (lateral === 'forward whirl') return 'forward_whirl';
  if (torsional === 'torsional oscillation') return 'torsional_oscillation';
  if (lateral === 'lateral vibration') return 'lateral_vibration';
  if (lateral === 'tumbling') return 'tumbling';
  return 'none';
}

const PLAYBOOK_FIRST = {
  none: 'keep_drilling', stick_slip: 'raise_rpm', torsional_oscillation: 'soft_torque',
  forward_whirl: 'reduce_rpm', backward_whirl: 'off_bottom_restart', tumbling: 'reduce_rpm',
  lateral_vibration: 'reduce_rpm',
};

/** Run a quiz of `seed` for `limit` questions (all when omitted), answering each with
 * `pick(found)` where `found` is the rule on status()'s states at the decision; returns
 * { last, expected } with the last quiz_status() seen (the end of the quiz when all). */
async function takeQuiz(page, seed, pick, limit = Infinity) {
  assert.equal(await call(page, 'quiz_start', seed), null);
  await until(page, async () => (await json(page, 'quiz_status'))?.seed === seed, 'the quiz started');
  assert.equal(await call(page, 'speed', 5), null);
  // A question runs 94-124 s of simulated time: the page (?test_hooks=1) fast-forwards 20 s
  // per poll, never past the quiz's stops, so the run is the same, only sooner.
  const forward = async () => assert.equal(await call(page, 'test_advance', 20), null);
  const expected = [];
  for (let k = 0; ; k++) {
    const q = await until(page, async () => {
      await forward();
      const x = await json(page, 'quiz_status');
      return x.stage === 'answering' && x.answers.length === k ? x : false;
    }, `question ${k + 1} at its decision`);
    assert.equal(q.question, k + 1);
    assert.equal(q.start, 'steady', 'every question starts in steady drilling');
    assert.ok(q.scenario && q.change && q.change_s < q.decision_s, JSON.stringify(q));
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
      await forward();
      const x = await json(page, 'quiz_status');
      return x.stage === 'verdict' ? x : false;
    }, `the verdict of question ${k + 1}`);
    assert.equal(v.revealed, true, 'the verdict reveals the downhole');
    assert.equal((await h.status(page)).revealed, true);
    const a = v.answers[k];
    assert.ok(Math.abs((await h.status(page)).t - a.verdict_s) < 0.01);
    assert.equal(a.found, found, `the quiz scored question ${k + 1} on the classifier's state`);
    assert.equal(a.scenario, q.scenario);
    assert.ok(v.steps.length > 0 && v.steps.every((x) => x.state === 'done'), JSON.stringify(v.steps));
    if (k + 1 === limit) return { last: v, expected };
    assert.equal(await call(page, 'quiz_next'), null);
    if (k + 1 === v.questions) {
      const last = await until(page, async () => {
        const x = await json(page, 'quiz_status');
        return x.stage === 'finished' ? x : false;
      }, 'the end of the quiz');
      return { last, expected };
    }
  }
}

test('a whole quiz with a fixed seed answered right, and its first questions answered wrong', { timeout: 2 * TEST_TIMEOUT_MS }, async () => {
  const problems = [];
  const { page } = await open('quiz', '?test_hooks=1', problems);
  // Five questions, five kinds (none, torsional oscillation, tumbling, stick-slip, forward
  // whirl), none of them the backward-whirl case (dt 2e-5: slow here).
  const seed = 6;
  // Right: the classifier's dysfunction and the playbook's first response, which the pool
  // test (crates/downhole-app/tests/quiz_pool.rs) finds curing every scenario natively; the
  // web build's model is bit-identical, so every part of every answer scores.
  const right = await takeQuiz(page, seed, (found) => [found, PLAYBOOK_FIRST[found]]);
  const answers = right.last.answers;
  assert.equal(new Set(right.expected).size, 5, `five kinds: ${right.expected}`);
  assert.ok(answers.every((a) => a.named_right && a.playbook_action && a.cured), JSON.stringify(answers));
  assert.equal(right.last.score, 15, `score ${right.last.score}`);
  assert.equal(right.last.max_score, 15);
  // The same seed again gives the same questions (the classifier finds the same states).
  // Wrong, for the first two: a name that is not the classifier's, and change nothing.
  const wrong = await takeQuiz(page, seed, (found) => [found === 'none' ? 'stick_slip' : 'none', 'keep_drilling'], 2);
  assert.deepEqual(wrong.expected, right.expected.slice(0, 2), 'same seed, same questions');
  let points = 0;
  for (const a of wrong.last.answers) {
    assert.equal(a.named_right, false);
    assert.equal(a.playbook_action, a.found === 'none', `keep drilling is the playbook's only for none: ${JSON.stringify(a)}`);
    assert.equal(a.cured, a.found === 'none', `changing nothing cures nothing: ${JSON.stringify(a)}`);
    points += a.points;
  }
  assert.equal(wrong.last.score, points);
  console.log(`quiz ${seed}: questions ${JSON.stringify(right.expected)}; right ${right.last.score}/15, wrong ${wrong.last.score}/6 after two`);
  assert.match(await call(page, 'quiz_answer', 'stick_slip', 'raise_rpm'), /no question|not 'answering'/);
  assert.deepEqual(problems, []);
  await page.close();
});
