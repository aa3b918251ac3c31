// The 3D view's form: curve preset, sampling, scheme, levels, camera options. It only reports
// what the user did (raw text included); the view decides what is valid.

import { CAMERA_PRESETS } from '../state/space';
import { setProp, setText } from '../ui/dom';
import { MAX_LEVEL, type SpaceViewState } from './state';

export type NumberField = 'samples' | 'phase' | 'r' | 'b' | 'points' | 'arity';

export type ControlEvent =
  | { kind: 'curve'; value: string }
  | { kind: 'number'; field: NumberField; text: string }
  | { kind: 'level'; level: number; on: boolean }
  | { kind: 'projection'; value: string }
  | { kind: 'flag'; field: 'context' | 'exact'; on: boolean }
  | { kind: 'reset-camera' }
  | { kind: 'camera'; value: string }
  | { kind: 'resample' };

export interface Controls {
  readonly element: HTMLElement;
  update(state: SpaceViewState): void;
  /** Only the camera's choice: a turn or a zoom changes nothing else of the form. */
  updateCamera(state: SpaceViewState): void;
}

/**
 * Levels offered as panels, every one a link may show (the figures use 1, 2 and 4): a level a
 * link shows without a box for it could not be taken off again.
 */
const LEVEL_CHOICES = Array.from({ length: MAX_LEVEL }, (_, i) => i + 1);

function labelled(text: string, control: HTMLElement): HTMLLabelElement {
  const label = document.createElement('label');
  const span = document.createElement('span');
  span.textContent = text;
  label.append(span, control);
  return label;
}

function numberInput(testid: string, step: string, min?: string): HTMLInputElement {
  const input = document.createElement('input');
  input.type = 'number';
  input.step = step;
  if (min !== undefined) input.min = min;
  input.dataset.testid = testid;
  return input;
}

function button(text: string, testid: string, onClick: () => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = text;
  b.dataset.testid = testid;
  b.addEventListener('click', onClick);
  return b;
}

/** A select of (value, text) options that emits its value on change. */
function selectOf(testid: string, options: readonly (readonly [string, string])[], onChange: (v: string) => void) {
  const select = document.createElement('select');
  select.dataset.testid = testid;
  for (const [value, text] of options) {
    const option = document.createElement('option');
    option.value = value;
    option.textContent = text;
    select.append(option);
  }
  select.addEventListener('change', () => onChange(select.value));
  return select;
}

/** The checkboxes of the levels shown, one per choice. */
function levelChoices(emit: (event: ControlEvent) => void): {
  box: HTMLFieldSetElement;
  boxes: Map<number, HTMLInputElement>;
} {
  const box = document.createElement('fieldset');
  box.dataset.testid = 'space-levels';
  const legend = document.createElement('legend');
  legend.textContent = 'Levels shown';
  box.append(legend);
  const boxes = new Map<number, HTMLInputElement>();
  for (const level of LEVEL_CHOICES) {
    const input = document.createElement('input');
    input.type = 'checkbox';
    input.dataset.testid = `space-level-${level}`;
    input.addEventListener('change', () => emit({ kind: 'level', level, on: input.checked }));
    boxes.set(level, input);
    const label = document.createElement('label');
    label.append(input, document.createTextNode(` ${level}`));
    box.append(label);
  }
  return { box, boxes };
}

/** The number fields, each reporting its text on change. */
function numberInputs(emit: (event: ControlEvent) => void): Record<NumberField, HTMLInputElement> {
  const numbers: Record<NumberField, HTMLInputElement> = {
    samples: numberInput('space-samples', '1', '3'),
    phase: numberInput('space-phase', 'any'),
    r: numberInput('space-r', 'any', '0'),
    b: numberInput('space-b', '0.05'),
    points: numberInput('space-points', '1', '2'),
    arity: numberInput('space-arity', '1', '2'),
  };
  for (const [field, input] of Object.entries(numbers) as [NumberField, HTMLInputElement][]) {
    input.addEventListener('change', () => emit({ kind: 'number', field, text: input.value }));
  }
  return numbers;
}

/** The preset cameras; the choice shows which one the camera is at, if any. */
function cameraSelect(emit: (event: ControlEvent) => void): HTMLSelectElement {
  const cameras = Object.entries(CAMERA_PRESETS).map(([id, p]) => [id, p.label] as const);
  return selectOf('space-camera', [['', 'Choose a view…'], ...cameras], (value) => {
    if (value !== '') emit({ kind: 'camera', value });
  });
}

/** The form; `tools` (if any) come first in its top row. */
export function createControls(emit: (event: ControlEvent) => void, tools?: HTMLElement): Controls {
  const element = document.createElement('form');
  element.className = 'space-controls';
  element.addEventListener('submit', (e) => e.preventDefault());
  const curves = [
    ['viviani', "Viviani's curve (24), Fig. 5"],
    ['baseball', 'Baseball seam (25), Fig. 6'],
  ] as const;
  const curve = selectOf('curve-preset', curves, (value) => emit({ kind: 'curve', value }));
  const numbers = numberInputs(emit);
  // The paper's two counts for Fig. 5: eight in the text, sixteen in the caption.
  const eight = button('8 (text)', 'samples-8', () => emit({ kind: 'number', field: 'samples', text: '8' }));
  const sixteen = button('16 (caption)', 'samples-16', () => emit({ kind: 'number', field: 'samples', text: '16' }));
  const sampleButtons = document.createElement('span');
  sampleButtons.className = 'space-sample-buttons';
  sampleButtons.append(eight, sixteen);
  const levels = levelChoices(emit);
  const projections = [
    ['ortho', 'orthographic'],
    ['persp', 'perspective'],
  ] as const;
  const projection = selectOf('space-projection', projections, (value) => emit({ kind: 'projection', value }));
  const flag = (field: 'context' | 'exact', testid: string): HTMLInputElement => {
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.dataset.testid = testid;
    box.addEventListener('change', () => emit({ kind: 'flag', field, on: box.checked }));
    return box;
  };
  const camera = cameraSelect(emit);
  const context = flag('context', 'space-context');
  const exact = flag('exact', 'space-exact');
  const bLabel = labelled('b', numbers.b);
  const samplesRow = [labelled('Samples n', numbers.samples), sampleButtons, labelled('Phase (°)', numbers.phase)];
  const rows: HTMLElement[][] = [
    [...(tools ? [tools] : []), labelled('Curve', curve)],
    [...samplesRow, labelled('r', numbers.r), bLabel],
    [labelled('Scheme points N', numbers.points), labelled('Arity a', numbers.arity)],
    [levels.box],
    [
      labelled('Projection', projection),
      labelled('Sphere and cylinder', context),
      labelled('Exact curve', exact),
      labelled('Camera', camera),
      button('Reset camera', 'space-reset', () => emit({ kind: 'reset-camera' })),
      button('Resample points', 'space-resample', () => emit({ kind: 'resample' })),
    ],
  ];
  for (const row of rows) {
    const div = document.createElement('div');
    div.className = 'space-controls-row';
    div.append(...row);
    element.append(div);
  }
  const contextText = context.previousElementSibling as HTMLElement;

  /** The preset the camera is at, or "Choose a view…" once it is turned away from every one. */
  const showCamera = (state: SpaceViewState): void => {
    const preset = Object.entries(CAMERA_PRESETS).find(([, p]) => p.yaw === state.yaw && p.pitch === state.pitch);
    setProp(camera, 'value', preset ? preset[0] : '');
  };

  return {
    element,
    updateCamera: showCamera,
    update(state) {
      curve.value = state.curve;
      for (const field of Object.keys(numbers) as NumberField[]) numbers[field].value = String(state[field]);
      // Written only when they change: this runs on every frame of a drag.
      setProp(bLabel, 'hidden', state.curve !== 'baseball');
      setProp(sampleButtons, 'hidden', state.curve !== 'viviani');
      for (const [level, box] of levels.boxes) box.checked = state.levels.includes(level);
      projection.value = state.projection;
      showCamera(state);
      context.checked = state.context;
      setText(contextText, state.curve === 'viviani' ? 'Sphere and cylinder' : 'Ball');
      exact.checked = state.exact;
    },
  };
}
