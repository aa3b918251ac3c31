// The scaling-function view's and the mask editor's slice of the state.

/** The scaling-function view's tabs: the plot, Tables I/II, the smoothness table. */
export type ScalingTab = 'plot' | 'mask' | 'smooth';
export const SCALING_TABS: readonly ScalingTab[] = ['plot', 'mask', 'smooth'];

/** A mask typed into the editor: arity, coefficient texts (checked by the core), first index (null: centred). */
export interface UserMaskSpec {
  readonly arity: number;
  readonly coefficients: readonly string[];
  readonly first: number | null;
}

export interface ScalingSlice {
  readonly tab: ScalingTab;
  /** Arities overlaid in the scaling plot besides `arity` (URL `sa`), ascending, unique. */
  readonly scalingArities: readonly number[];
  /** Derivatives shown under the scaling plot (URL `deriv`): 0, 1 or 2. */
  readonly deriv: 0 | 1 | 2;
  /** Whether Tables I/II show each entry's decimal under it (URL `dec`); else it is the entry's tooltip. */
  readonly decimals: boolean;
  /** The mask editor's mask (URL `um`, `ua`, `uf`), or null. */
  readonly userMask: UserMaskSpec | null;
}

export const DEFAULT_SCALING: ScalingSlice = {
  tab: 'plot',
  scalingArities: [],
  deriv: 0,
  decimals: false,
  userMask: null,
};
