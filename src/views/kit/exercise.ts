/**
 * Exercises: "predict the next step" on a recorded trace. A widget says, for a
 * position of its timeline, which question the next event answers ("which child
 * is visited next?", "which cell does the DDA enter next?") with a few choices
 * and the right one read from the trace itself, so the grade is the real next
 * event, never a second solution. The explanation after an answer is the next
 * step's own caption.
 *
 * Turned on by the widget parameter `exercise=1` (EXERCISE_PARAMS). With
 * `class=1`, or inside a deck in class mode, a choice is only marked until the lecturer presses
 * Reveal: the room votes first, the answer comes after. The tally stays in this
 * browser (localStorage, key `spl.exercise.<widget>`); nothing is sent anywhere.
 */
import type { Cursor } from '../base/cursor';
import { el } from '../base/dom';
import { t } from '../base/i18n';

/** Spread into a widget's schema: `exercise=1` asks questions, `class=1` hides the answers until revealed. */
export const EXERCISE_PARAMS = {
  exercise: { kind: 'bool', default: false },
  class: { kind: 'bool', default: false },
} as const;

export interface ExerciseValues { exercise: boolean; class: boolean }

export interface ExerciseChoice { id: string; label: string }

/** A question asked at a position: the next event (at position + 1) is its answer. */
export interface Question {
  prompt: string;
  choices: ExerciseChoice[];
  /** The id of the choice the trace's next event is. */
  answer: string;
}

export interface ExerciseSource {
  /** The question asked at `index` (the cursor's position), or null: nothing to predict here. */
  ask(index: number): Question | null;
  /** Why the answer is right: usually the caption of the step at index + 1. */
  explain(index: number): string;
}

interface Tally { right: number; asked: number }

export class Exercise {
  readonly element: HTMLElement;
  private readonly prompt = el('p', { class: 'exercise-prompt', 'data-testid': 'exercise-prompt' });
  private readonly choices = el('div', { class: 'exercise-choices', role: 'group', 'data-testid': 'exercise-choices' });
  private readonly verdict = el('p', { class: 'exercise-verdict', 'aria-live': 'polite', 'data-testid': 'exercise-verdict' });
  private readonly tallyLine = el('p', { class: 'exercise-tally', 'data-testid': 'exercise-tally' });
  private readonly revealButton: HTMLButtonElement;
  /** This session's answers by position; a revisited question shows its verdict again. */
  private readonly answers = new Map<number, { choice: string; revealed: boolean }>();
  private question: Question | null = null;
  private readonly unsubscribe: () => void;

  constructor(private readonly name: string, private readonly cursor: Cursor, private readonly source: ExerciseSource,
    private readonly classFlag: boolean) {
    this.revealButton = el('button', { type: 'button', class: 'exercise-reveal', 'data-testid': 'exercise-reveal', hidden: true },
      t('Reveal the answer', 'Показать ответ'));
    this.revealButton.addEventListener('click', () => this.reveal());
    const next = el('button', { type: 'button', 'data-testid': 'exercise-next' }, t('Next question ▸', 'Следующий вопрос ▸'));
    next.addEventListener('click', () => this.nextQuestion());
    this.element = el('section', {
      class: 'exercise', 'data-testid': 'exercise', 'aria-label': t('Exercise: predict the next step', 'Упражнение: предскажите следующий шаг'),
    },
    el('div', { class: 'exercise-head' }, el('h3', {}, t('Predict the next step', 'Предскажите следующий шаг')), this.tallyLine),
    this.prompt,
    el('div', { class: 'exercise-row' }, this.choices, el('div', { class: 'exercise-actions' }, this.revealButton, next)),
    this.verdict);
    this.unsubscribe = cursor.onChange(() => this.show());
  }

  /** Class mode: the widget's `class=1`, or a deck in class mode around it (the deck's own toggle). */
  private get classMode(): boolean {
    return this.classFlag || this.element.closest('.class-mode') !== null;
  }

  /** True while a question waits for its answer (a click in the picture then answers it). */
  get open(): boolean {
    return this.question !== null && !this.answers.has(this.cursor.index);
  }

  /** Moves the cursor to the first question from the start, when the trace has one. */
  toFirstQuestion(): void {
    if (this.source.ask(this.cursor.index)) { this.show(); return; }
    this.nextQuestion();
  }

  /** Answers the open question with the choice `id` (a button, or a click in the picture). */
  answer(id: string): void {
    if (!this.open || !this.question?.choices.some((c) => c.id === id)) return;
    this.answers.set(this.cursor.index, { choice: id, revealed: !this.classMode });
    if (!this.classMode) this.count(id === this.question.answer);
    this.show();
  }

  /** Redraws for the cursor's position: the question and its choices, and the verdict once answered. */
  show(): void {
    const index = this.cursor.index;
    this.question = index < this.cursor.length ? this.source.ask(index) : null;
    const q = this.question, given = this.answers.get(index);
    this.element.classList.toggle('has-question', q !== null);
    this.prompt.textContent = q ? q.prompt
      : t('No question at this step: step on, or go to the next question.', 'На этом шаге вопроса нет: шагайте дальше или к следующему вопросу.');
    this.choices.replaceChildren(...(q?.choices ?? []).map((c) => {
      const b = el('button', { type: 'button', 'data-choice': c.id, 'data-testid': `exercise-choice-${c.id}`, 'aria-pressed': given?.choice === c.id ? 'true' : 'false' }, c.label);
      if (given) b.disabled = true;
      if (given?.revealed && c.id === q!.answer) b.classList.add('is-answer');
      if (given?.revealed && c.id === given.choice && c.id !== q!.answer) b.classList.add('is-wrong');
      b.addEventListener('click', () => this.answer(c.id));
      return b;
    }));
    this.revealButton.hidden = !(q && given && !given.revealed);
    if (!q || !given) this.verdict.textContent = '';
    else if (!given.revealed) this.verdict.textContent = t('Answer noted. Reveal it when the room has voted.', 'Ответ отмечен. Откройте его, когда все проголосуют.');
    else {
      const right = given.choice === q.answer;
      const label = q.choices.find((c) => c.id === q.answer)?.label ?? q.answer;
      this.verdict.textContent = (right ? t('Right. ', 'Верно. ') : t(`Not this one: the answer is ${label}. `, `Не так: ответ — ${label}. `))
        + t('Next step: ', 'Следующий шаг: ') + this.source.explain(index);
    }
    this.verdict.dataset.grade = !q || !given ? '' : !given.revealed ? 'hidden' : given.choice === q.answer ? 'right' : 'wrong';
    const tally = this.tally();
    this.tallyLine.textContent = t(`In this browser: ${tally.right} right of ${tally.asked}. Kept here only, never sent.`,
      `В этом браузере: верно ${tally.right} из ${tally.asked}. Хранится только здесь, никуда не отправляется.`);
  }

  dispose(): void {
    this.unsubscribe();
  }

  /** Class mode: shows the answer and the explanation of the noted choice. */
  private reveal(): void {
    const given = this.answers.get(this.cursor.index);
    if (!given || given.revealed || !this.question) return;
    given.revealed = true;
    this.count(given.choice === this.question.answer);
    this.show();
  }

  private nextQuestion(): void {
    for (let i = this.cursor.index + 1; i < this.cursor.length; i++) {
      if (this.source.ask(i)) { this.cursor.seek(i); return; }
    }
    this.show();
  }

  private tally(): Tally {
    try {
      const stored = JSON.parse(localStorage.getItem(this.key()) ?? '') as Tally;
      if (Number.isInteger(stored.right) && Number.isInteger(stored.asked)) return stored;
    } catch { /* nothing stored yet, or storage off: start from zero */ }
    return { right: 0, asked: 0 };
  }

  private count(right: boolean): void {
    const tally = this.tally();
    tally.asked++;
    if (right) tally.right++;
    try { localStorage.setItem(this.key(), JSON.stringify(tally)); } catch { /* private mode: the tally lives only on screen */ }
  }

  private key(): string {
    return `spl.exercise.${this.name}`;
  }
}
