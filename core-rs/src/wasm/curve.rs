//! `Curve`: a polyline kept in wasm memory (a refined level), refined into by `Scheme` and
//! `UserMask` and reduced for each view it is drawn in, so that a dragged point's levels are made
//! and reduced without crossing into JavaScript.
//!
//! Curves are named by number (`id()`) where another object takes them: a `Curve` object given
//! as an argument would be read through its JavaScript properties (caller code, and a pointer
//! the caller could forge); a number is read exactly (see `args`).

use super::args::{error, float64_array, float64_fixed, number, u32_arg, u32_in};
use super::{js_err, MAX_INPUT_VALUES};
use crate::{nearest, reduce, Affine, Camera, Reduced, Refiner, Screen, MAX_DIM};
use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::{Rc, Weak};
use wasm_bindgen::prelude::*;

/// The points of a curve, and what its last reduction kept.
struct Polyline {
    coords: Vec<f64>,
    dim: usize,
    reduced: Reduced,
}

/// The live curves by id (each entry is removed when its `Curve` is freed).
#[derive(Default)]
struct Registry {
    next: u32,
    live: HashMap<u32, Weak<RefCell<Polyline>>>,
}

thread_local! {
    static CURVES: RefCell<Registry> = RefCell::new(Registry::default());
}

/// The live curve with the id in `value` (argument `name`).
fn live(value: &JsValue, name: &str) -> Result<(u32, Rc<RefCell<Polyline>>), JsError> {
    let id = u32_arg(value, name)?;
    let found = CURVES.with(|c| c.borrow().live.get(&id).and_then(Weak::upgrade));
    found.map(|p| (id, p)).ok_or_else(|| error(format!("{name} is not the id of a live Curve, got {id}")))
}

/// `refineCurve(from, levels, closed, into)` of `Scheme` and `UserMask`: the points of curve
/// `from` refined `levels` times into curve `into` (its buffer reused). When the refinement is
/// refused (over the budget) `into` is left as it was; a failure past that check leaves it empty.
pub(super) fn refine_curve(
    refiner: &Refiner,
    from: &JsValue,
    levels: &JsValue,
    closed: &JsValue,
    into: &JsValue,
) -> Result<(), JsError> {
    let (from_id, source) = live(from, "from")?;
    let levels = u32_arg(levels, "levels")?;
    let closed = super::args::boolean(closed, "closed")?;
    let (into_id, target) = live(into, "into")?;
    if from_id == into_id {
        return Err(error(format!("from and into must be two curves, both are {from_id}")));
    }
    let topology = super::topology(closed);
    let source = source.borrow();
    let mut target = target.borrow_mut();
    refiner.checked_output_count(source.coords.len() / source.dim, levels, topology).map_err(js_err)?;
    let done = refiner.refine_into(&source.coords, source.dim, levels, topology, &mut target.coords);
    target.dim = source.dim;
    target.reduced = Reduced::new();
    if done.is_err() {
        target.coords.clear();
    }
    done.map_err(js_err)
}

/// A polyline kept in wasm memory (a refined level), reduced for each view it is drawn in
/// (`reduce2d`, `reduce3d`: the points a screen shows, within a tolerance, and their indices),
/// and read whole through a view (`coordsPtr`) or a copy (`coords`) when all of it is needed.
#[wasm_bindgen]
pub struct Curve {
    id: u32,
    line: Rc<RefCell<Polyline>>,
}

impl Drop for Curve {
    fn drop(&mut self) {
        CURVES.with(|c| c.borrow_mut().live.remove(&self.id));
    }
}

#[wasm_bindgen]
impl Curve {
    /// `new Curve(coords, dim)`: a copy of `coords`, points of `dim` (1 to 4) coordinates.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] coords: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] dim: JsValue,
    ) -> Result<Curve, JsError> {
        let coords = float64_array(&coords, "coords", MAX_INPUT_VALUES)?;
        let dim = super::drawing::dim_arg(&dim)?;
        if !(1..=MAX_DIM).contains(&dim) {
            return Err(js_err(crate::Error::UnsupportedDimension { dim, max: MAX_DIM }));
        }
        if coords.len() % dim != 0 {
            return Err(js_err(crate::Error::RaggedBuffer { len: coords.len(), dim }));
        }
        let line = Rc::new(RefCell::new(Polyline { coords, dim, reduced: Reduced::new() }));
        let id = CURVES.with(|c| {
            let mut registry = c.borrow_mut();
            registry.next = registry.next.checked_add(1).ok_or_else(|| error("too many curves were made".into()))?;
            let id = registry.next;
            registry.live.insert(id, Rc::downgrade(&line));
            Ok::<u32, JsError>(id)
        })?;
        Ok(Curve { id, line })
    }

    /// The number `refineCurve` knows this curve by (never reused).
    pub fn id(&self) -> u32 {
        self.id
    }

    /// Number of points.
    #[wasm_bindgen(js_name = pointCount)]
    pub fn point_count(&self) -> usize {
        let line = self.line.borrow();
        line.coords.len() / line.dim
    }

    /// Coordinates per point.
    pub fn dim(&self) -> usize {
        self.line.borrow().dim
    }

    /// Address of the coordinates in wasm memory: `new Float64Array(memory.buffer, ptr,
    /// pointCount * dim)` reads them without a copy, until this curve changes or memory grows.
    #[wasm_bindgen(js_name = coordsPtr)]
    pub fn coords_ptr(&self) -> usize {
        self.line.borrow().coords.as_ptr() as usize
    }

    /// A copy of the coordinates.
    pub fn coords(&self) -> js_sys::Float64Array {
        js_sys::Float64Array::from(self.line.borrow().coords.as_slice())
    }

    /// Reduces a 2D curve for the view `(x, y) -> (a x + c y + e, b x + d y + f)`, `view =
    /// [a, b, c, d, e, f]`, on a `width` x `height` pixel screen grown by `margin`, to within
    /// `tolerance` pixels (and a relative arc-length error `lengthError`, `Infinity` for solid
    /// lines); returns the number of points kept (read by `reducedCoords`, `reducedIndices`).
    pub fn reduce2d(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] view: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] width: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] height: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] margin: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] tolerance: JsValue,
        #[wasm_bindgen(js_name = lengthError, unchecked_param_type = "number")] length_error: JsValue,
    ) -> Result<usize, JsError> {
        let map = Affine(float64_fixed::<6>(&view, "view")?);
        let screen = screen_of([&width, &height, &margin, &tolerance, &length_error])?;
        self.reduce_with(2, "reduce2d", &map, &screen)
    }

    /// Reduces a 3D curve for the 3D view's camera (`rotation` world to view, row-major 3 x 3;
    /// `center` and `radius` of the scene; `scale` pixels per unit; the centre's pixel
    /// `originX`, `originY`; `eye` the perspective eye distance, or 0 for orthographic; `layers`
    /// depth slices) on a `width` x `height` screen, as `reduce2d`.
    #[allow(clippy::too_many_arguments)]
    pub fn reduce3d(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] rotation: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] center: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] radius: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] scale: JsValue,
        #[wasm_bindgen(js_name = originX, unchecked_param_type = "number")] origin_x: JsValue,
        #[wasm_bindgen(js_name = originY, unchecked_param_type = "number")] origin_y: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] eye: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] layers: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] width: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] height: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] margin: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] tolerance: JsValue,
        #[wasm_bindgen(js_name = lengthError, unchecked_param_type = "number")] length_error: JsValue,
    ) -> Result<usize, JsError> {
        let rotation = float64_fixed::<9>(&rotation, "rotation")?;
        let center = float64_fixed::<3>(&center, "center")?;
        let (radius, scale) = (number(&radius, "radius")?, number(&scale, "scale")?);
        let origin = [number(&origin_x, "originX")?, number(&origin_y, "originY")?];
        let eye = number(&eye, "eye")?;
        let layers = u32_in(&layers, "layers", 1, u32::MAX)?;
        let screen = screen_of([&width, &height, &margin, &tolerance, &length_error])?;
        let eye = (eye != 0.0).then_some(eye);
        let camera = Camera::new(rotation, center, radius, scale, origin, eye, layers).map_err(js_err)?;
        self.reduce_with(3, "reduce3d", &camera, &screen)
    }

    /// The point of a 2D curve nearest to the screen position `(x, y)` under `view` (as
    /// `reduce2d`), if closer than `tolerance` pixels: `[index, squared distance]`, else `[]`.
    pub fn nearest2d(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] view: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] x: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] tolerance: JsValue,
    ) -> Result<Vec<f64>, JsError> {
        let map = Affine(float64_fixed::<6>(&view, "view")?);
        let (x, y, tolerance) = (number(&x, "x")?, number(&y, "y")?, number(&tolerance, "tolerance")?);
        let line = self.line.borrow();
        expect_dim(&line, 2, "nearest2d")?;
        let hit = nearest(&line.coords, &map, x, y, tolerance).map_err(js_err)?;
        Ok(hit.map_or_else(Vec::new, |(i, d2)| vec![i as f64, d2]))
    }

    /// The coordinates of the points the last reduction kept.
    #[wasm_bindgen(js_name = reducedCoords)]
    pub fn reduced_coords(&self) -> js_sys::Float64Array {
        js_sys::Float64Array::from(self.line.borrow().reduced.coords())
    }

    /// Their indices in the curve, increasing.
    #[wasm_bindgen(js_name = reducedIndices)]
    pub fn reduced_indices(&self) -> js_sys::Uint32Array {
        js_sys::Uint32Array::from(self.line.borrow().reduced.indices())
    }

    /// The box of the points the last reduction left out in runs beyond the screen: least then
    /// greatest of each coordinate (`2 * dim` numbers), or empty when there were none. With the
    /// kept points it bounds the whole curve, to within the tolerance (a view fitted to it all).
    #[wasm_bindgen(js_name = outsideBounds)]
    pub fn outside_bounds(&self) -> Vec<f64> {
        let line = self.line.borrow();
        line.reduced.outside_bounds(line.dim).map_or_else(Vec::new, |(lo, hi)| [lo, hi].concat())
    }
}

/// What a reduction shares (not exported).
impl Curve {
    fn reduce_with<M: crate::ScreenMap>(
        &mut self,
        dim: usize,
        call: &str,
        map: &M,
        screen: &Screen,
    ) -> Result<usize, JsError> {
        let mut line = self.line.borrow_mut();
        expect_dim(&line, dim, call)?;
        let Polyline { coords, reduced, .. } = &mut *line;
        reduce(coords, map, screen, reduced).map_err(js_err)?;
        Ok(reduced.len())
    }
}

/// `width, height, margin, tolerance, lengthError` of both reductions.
fn screen_of(values: [&JsValue; 5]) -> Result<Screen, JsError> {
    let [width, height, margin, tolerance, length_error] = values;
    Ok(Screen {
        width: number(width, "width")?,
        height: number(height, "height")?,
        margin: number(margin, "margin")?,
        tolerance: number(tolerance, "tolerance")?,
        length_error: number(length_error, "lengthError")?,
    })
}

fn expect_dim(line: &Polyline, dim: usize, call: &str) -> Result<(), JsError> {
    if line.dim == dim {
        return Ok(());
    }
    let detail = format!("{call} takes points of {dim} coordinates, this curve has {}", line.dim);
    Err(js_err(crate::Error::OutOfRange { what: "dimension", detail }))
}
