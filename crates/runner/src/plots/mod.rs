//! PNG figures with plotters' bitmap backend and a bundled font
//! (DejaVu Sans, `assets/`), so no system fonts are needed.

use std::path::Path;
use std::sync::Once;

use anyhow::{Result, anyhow};
use env_grid::Grid;
use ndarray::ArrayView2;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::files::write_atomic_with;

mod delta;
pub use delta::{DeltaPanel, deltas};

const FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

pub(crate) fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The bytes are a valid TrueType font, checked by a unit test.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

fn err(e: impl std::fmt::Display) -> anyhow::Error {
    anyhow!("plotting: {e}")
}

/// Agent colours, distinguishable on white.
const PALETTE: [RGBColor; 9] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(23, 190, 207),
];

pub fn color(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// Agents' paths over the map (paper Fig. 10): obstacles black, one colour per
/// agent, a circle at each start and a square of the agent's colour, outlined
/// in white, at each end (black would read as an obstacle).
pub fn trajectories(path: &Path, grid: &Grid, paths: &[Vec<(usize, usize)>], title: &str) -> Result<()> {
    on_map(path, grid, title, |chart| {
        obstacles(chart, grid)?;
        agent_paths(chart, paths)
    })
}

/// A PNG whose plot area is the map, row 0 at the top, one unit per cell.
fn on_map(
    path: &Path,
    grid: &Grid,
    title: &str,
    draw: impl FnOnce(&mut Chart<'_, '_>) -> Result<()>,
) -> Result<()> {
    write_atomic_with(path, |tmp| on_map_at(tmp, grid, title, draw))
}

fn on_map_at(
    path: &Path,
    grid: &Grid,
    title: &str,
    draw: impl FnOnce(&mut Chart<'_, '_>) -> Result<()>,
) -> Result<()> {
    let root = BitMapBackend::new(path, map_picture_size(grid)).into_drawing_area();
    draw_on_map(root, grid, title, draw)
}

/// Width and height in pixels of a picture of `grid`.
pub fn map_picture_size(grid: &Grid) -> (u32, u32) {
    let (h, w) = (grid.height() as f64, grid.width() as f64);
    let scale = (600.0 / w.max(h)).max(4.0);
    ((w * scale) as u32 + 60, (h * scale) as u32 + 70)
}

/// The picture [`trajectories`] writes, as `height × width × 3` RGB bytes in
/// row-major order (the Python module's `render()`).
pub fn trajectories_rgb(grid: &Grid, paths: &[Vec<(usize, usize)>], title: &str) -> Result<Vec<u8>> {
    let (width, height) = map_picture_size(grid);
    let mut pixels = vec![0u8; width as usize * height as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut pixels, (width, height)).into_drawing_area();
        draw_on_map(root, grid, title, |chart| {
            obstacles(chart, grid)?;
            agent_paths(chart, paths)
        })?;
    }
    Ok(pixels)
}

fn draw_on_map(
    root: DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
    grid: &Grid,
    title: &str,
    draw: impl FnOnce(&mut Chart<'_, '_>) -> Result<()>,
) -> Result<()> {
    register_font();
    let (h, w) = (grid.height() as f64, grid.width() as f64);
    root.fill(&WHITE).map_err(err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(20)
        .y_label_area_size(30)
        .build_cartesian_2d(0f64..w, h..0f64)
        .map_err(err)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(6)
        .y_labels(6)
        .x_label_formatter(&|x| format!("{x:.0}"))
        .y_label_formatter(&|y| format!("{y:.0}"))
        .draw()
        .map_err(err)?;
    draw(&mut chart)?;
    root.present().map_err(err)?;
    Ok(())
}

fn agent_paths(chart: &mut Chart<'_, '_>, paths: &[Vec<(usize, usize)>]) -> Result<()> {
    for (agent_idx, agent_path) in paths.iter().enumerate() {
        let c = color(agent_idx);
        let points: Vec<(f64, f64)> =
            agent_path.iter().map(|&(r, col)| (col as f64 + 0.5, r as f64 + 0.5)).collect();
        chart.draw_series(LineSeries::new(points.clone(), c.stroke_width(2))).map_err(err)?;
        if let (Some(&first), Some(&last)) = (points.first(), points.last()) {
            chart.draw_series(std::iter::once(Circle::new(first, 5, c.filled()))).map_err(err)?;
            let end = [(last.0 - 0.7, last.1 - 0.7), (last.0 + 0.7, last.1 + 0.7)];
            chart.draw_series(std::iter::once(Rectangle::new(end, c.filled()))).map_err(err)?;
            chart.draw_series(std::iter::once(Rectangle::new(end, WHITE.stroke_width(2)))).map_err(err)?;
        }
    }
    Ok(())
}

type Chart<'a, 'b> = ChartContext<'a, BitMapBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

fn obstacles(chart: &mut Chart<'_, '_>, grid: &Grid) -> Result<()> {
    let mut cells = Vec::new();
    for r in 0..grid.height() {
        for c in 0..grid.width() {
            if !grid.is_free(r, c) {
                cells.push(Rectangle::new(
                    [(c as f64, r as f64), (c as f64 + 1.0, r as f64 + 1.0)],
                    BLACK.filled(),
                ));
            }
        }
    }
    chart.draw_series(cells).map_err(err)?;
    Ok(())
}

/// The final entropy map (paper Fig. 12): e(λ) per free cell from white (0)
/// through yellow to dark red (`max`), obstacles black, with its colour bar.
pub fn entropy_map(path: &Path, grid: &Grid, entropy: ArrayView2<f64>, max: f64, title: &str) -> Result<()> {
    heat_map(path, grid, entropy, max, title, "e(λ)")
}

/// Steps since each free cell was last seen at the end of an episode, from
/// white (just seen) to dark red (`max`, the longest), obstacles black, with
/// its colour bar.
pub fn idleness_map(
    path: &Path,
    grid: &Grid,
    idleness: ArrayView2<f64>,
    max: f64,
    title: &str,
) -> Result<()> {
    heat_map(path, grid, idleness, max, title, "steps unseen")
}

/// A heat map of `values` (0..`max`) over the free cells, with a colour bar
/// labelled `unit` at the right.
fn heat_map(
    path: &Path,
    grid: &Grid,
    values: ArrayView2<f64>,
    max: f64,
    title: &str,
    unit: &str,
) -> Result<()> {
    write_atomic_with(path, |tmp| {
        register_font();
        let (width, height) = map_picture_size(grid);
        let root = BitMapBackend::new(tmp, (width + COLOUR_BAR_WIDTH, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (map_area, bar_area) = root.split_horizontally(width);
        draw_on_map(map_area, grid, title, |chart| {
            heat_cells(chart, grid, values, max)?;
            obstacles(chart, grid)
        })?;
        colour_bar(&bar_area, max, unit)?;
        root.present().map_err(err)?;
        Ok(())
    })
}

/// Pixels a heat map's colour bar adds to the picture's width.
const COLOUR_BAR_WIDTH: u32 = 90;

/// A vertical colour bar of the heat scale from 0 (bottom) to `max` (top).
fn colour_bar(
    area: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
    max: f64,
    unit: &str,
) -> Result<()> {
    let (_, h) = area.dim_in_pixel();
    let (top, bottom) = (40i32, h as i32 - 40);
    let (left, right) = (8i32, 24i32);
    for y in top..bottom {
        let v = f64::from(bottom - 1 - y) / f64::from((bottom - top - 1).max(1));
        area.draw(&Rectangle::new([(left, y), (right, y + 1)], heat(v).filled())).map_err(err)?;
    }
    area.draw(&Rectangle::new([(left, top), (right, bottom)], BLACK.stroke_width(1))).map_err(err)?;
    let font = ("sans-serif", 12).into_font();
    let digits = if max >= 10.0 { 0 } else { 3 };
    for (v, y) in [(max, top), (max / 2.0, (top + bottom) / 2), (0.0, bottom)] {
        area.draw(&Text::new(format!("{v:.digits$}"), (right + 4, y - 6), font.clone())).map_err(err)?;
    }
    area.draw(&Text::new(unit.to_string(), (left, top - 22), font)).map_err(err)?;
    Ok(())
}

fn heat_cells(chart: &mut Chart<'_, '_>, grid: &Grid, values: ArrayView2<f64>, max: f64) -> Result<()> {
    let mut cells = Vec::new();
    for r in 0..grid.height() {
        for c in 0..grid.width() {
            if grid.is_free(r, c) {
                let v = (values[[r, c]] / max.max(1e-12)).clamp(0.0, 1.0);
                cells.push(Rectangle::new(
                    [(c as f64, r as f64), (c as f64 + 1.0, r as f64 + 1.0)],
                    heat(v).filled(),
                ));
            }
        }
    }
    chart.draw_series(cells).map_err(err)?;
    Ok(())
}

/// White → yellow → red → dark red.
fn heat(v: f64) -> RGBColor {
    let [r, g, b] = heat_rgb(v);
    RGBColor(r, g, b)
}

/// The heat scale as RGB bytes, `v` clamped to 0..=1: the one formula the
/// PNGs, the GIFs and the episode page all draw λ and entropy with.
pub fn heat_rgb(v: f64) -> [u8; 3] {
    let lerp = |a: f64, b: f64, t: f64| (a + (b - a) * t).round() as u8;
    let v = v.clamp(0.0, 1.0);
    if v < 0.5 {
        [255, 255, lerp(255.0, 0.0, v / 0.5)]
    } else {
        let t = (v - 0.5) / 0.5;
        [lerp(255.0, 140.0, t), lerp(255.0, 0.0, t), 0]
    }
}

/// Named series of (x, y) points on shared axes (training curves, Fig. 11).
pub fn curves(
    path: &Path,
    series: &[(String, Vec<(f64, f64)>)],
    title: &str,
    x_label: &str,
    y_label: &str,
) -> Result<()> {
    write_atomic_with(path, |tmp| curves_at(tmp, series, title, x_label, y_label))
}

fn curves_at(
    path: &Path,
    series: &[(String, Vec<(f64, f64)>)],
    title: &str,
    x_label: &str,
    y_label: &str,
) -> Result<()> {
    let points = series.iter().flat_map(|(_, p)| p.iter().copied());
    let (x_max, y_range) = bounds(points);
    line_chart(path, title, x_label, y_label, x_max, y_range, |chart| {
        for (i, (name, pts)) in series.iter().enumerate() {
            let c = color(i);
            chart
                .draw_series(LineSeries::new(pts.clone(), c.stroke_width(2)))
                .map_err(err)?
                .label(name.clone())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        }
        Ok(())
    })
}

/// The axes of a line chart of `points`: x from 0 to the largest x (at
/// least 1), y over the points' range padded by 5 % (0..1 when empty).
fn bounds(points: impl Iterator<Item = (f64, f64)>) -> (f64, std::ops::Range<f64>) {
    let (mut x_max, mut y_min, mut y_max) = (1f64, f64::INFINITY, f64::NEG_INFINITY);
    for (x, y) in points {
        x_max = x_max.max(x);
        y_min = y_min.min(y);
        y_max = y_max.max(y);
    }
    if !y_min.is_finite() {
        (y_min, y_max) = (0.0, 1.0);
    }
    let pad = ((y_max - y_min) * 0.05).max(1e-6);
    (x_max, (y_min - pad)..(y_max + pad))
}

type LineChart<'a, 'b> = ChartContext<'a, BitMapBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// An 800 × 500 chart with a caption, labelled axes and a legend at the
/// lower right; `draw` adds the series.
fn line_chart(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    x_max: f64,
    y_range: std::ops::Range<f64>,
    draw: impl FnOnce(&mut LineChart<'_, '_>) -> Result<()>,
) -> Result<()> {
    register_font();
    let y_span = y_range.end - y_range.start;
    let root = BitMapBackend::new(path, (800, 500)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(15)
        .margin_right(40)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0f64..x_max, y_range)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .x_label_formatter(&|x| tick(*x, x_max))
        .y_label_formatter(&|y| tick(*y, y_span))
        .draw()
        .map_err(err)?;
    draw(&mut chart)?;
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(SeriesLabelPosition::LowerRight)
        .draw()
        .map_err(err)?;
    root.present().map_err(err)?;
    Ok(())
}

/// The label of a chart whose x axis has one unit-wide slot per name: the
/// name at a slot's middle, nothing at its edges.
fn slot_label(names: &[String], x: f64) -> String {
    let i = x.floor() as usize;
    if (x - i as f64 - 0.5).abs() < 0.26 { names.get(i).cloned().unwrap_or_default() } else { String::new() }
}

/// A tick label on an axis spanning `span`: whole numbers where the span is
/// 10 or more (thousands of steps as `K`), else two decimals.
fn tick(v: f64, span: f64) -> String {
    if span >= 10.0 {
        let rounded = v.round();
        if rounded.abs() >= 10_000.0 && rounded % 1000.0 == 0.0 {
            format!("{}K", rounded / 1000.0)
        } else {
            format!("{rounded:.0}")
        }
    } else {
        format!("{v:.2}")
    }
}

/// One learner's curve: per x, the mean over seeds and its 95 % CI
/// half-width, and where its plateau criterion first held, if it did.
#[derive(Debug, Clone)]
pub struct BandSeries {
    pub name: String,
    pub points: Vec<(f64, f64, f64)>,
    pub plateau: Option<f64>,
}

/// Learning curves with their 95 % CI bands, and horizontal reference lines
/// (the planners' returns), into a PNG.
pub fn bands(
    path: &Path,
    series: &[BandSeries],
    references: &[(String, f64)],
    title: &str,
    x_label: &str,
    y_label: &str,
) -> Result<()> {
    write_atomic_with(path, |tmp| bands_at(tmp, series, references, title, x_label, y_label))
}

fn bands_at(
    path: &Path,
    series: &[BandSeries],
    references: &[(String, f64)],
    title: &str,
    x_label: &str,
    y_label: &str,
) -> Result<()> {
    let band_edges =
        series.iter().flat_map(|s| s.points.iter()).flat_map(|&(x, m, ci)| [(x, m - ci), (x, m + ci)]);
    let (x_max, y_range) = bounds(band_edges.chain(references.iter().map(|&(_, y)| (0.0, y))));
    line_chart(path, title, x_label, y_label, x_max, y_range, |chart| {
        for (i, band) in series.iter().enumerate() {
            let c = color(i);
            let mut outline: Vec<(f64, f64)> = band.points.iter().map(|&(x, m, ci)| (x, m + ci)).collect();
            outline.extend(band.points.iter().rev().map(|&(x, m, ci)| (x, m - ci)));
            if band.points.len() > 1 {
                chart
                    .draw_series(std::iter::once(Polygon::new(outline, c.mix(0.18).filled())))
                    .map_err(err)?;
            }
            chart
                .draw_series(LineSeries::new(band.points.iter().map(|&(x, m, _)| (x, m)), c.stroke_width(2)))
                .map_err(err)?
                .label(band.name.clone())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        }
        for (i, band) in series.iter().enumerate() {
            let Some(at) = band.plateau else { continue };
            let Some(&(x, m, _)) = band.points.iter().find(|p| p.0 >= at) else { continue };
            let c = color(i);
            chart.draw_series(std::iter::once(TriangleMarker::new((x, m), 9, c.filled()))).map_err(err)?;
            chart
                .draw_series(std::iter::once(TriangleMarker::new((x, m), 9, BLACK.stroke_width(1))))
                .map_err(err)?;
        }
        if series.iter().any(|b| b.plateau.is_some()) {
            chart
                .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
                .map_err(err)?
                .label("▲ plateau")
                .legend(|(x, y)| TriangleMarker::new((x + 10, y), 6, BLACK.filled()));
        }
        for (k, (name, y)) in references.iter().enumerate() {
            let c = color(series.len() + k);
            let line = [(0.0, *y), (x_max, *y)];
            chart
                .draw_series(DashedLineSeries::new(line, 8, 6, c.stroke_width(2)))
                .map_err(err)?
                .label(name.clone())
                .legend(move |(x, y)| {
                    plotters::element::DashedPathElement::new(
                        vec![(x, y), (x + 22, y)],
                        8,
                        6,
                        c.stroke_width(2),
                    )
                });
        }
        Ok(())
    })
}

/// One line of [`by_agent_count`]: a metric at 3, 6 and 9 agents.
#[derive(Debug, Clone)]
pub struct AgentSeries {
    pub name: String,
    /// Palette index; ours and the paper's line of one algorithm share it.
    pub color: usize,
    pub points: Vec<(f64, f64)>,
    /// The paper's numbers: thin line, hollow markers, not in the legend.
    pub paper: bool,
}

/// Side-by-side panels (one per map) of a metric against the agent count.
pub fn by_agent_count(
    path: &Path,
    panels: &[(String, Vec<AgentSeries>)],
    title: &str,
    y_label: &str,
) -> Result<()> {
    write_atomic_with(path, |tmp| by_agent_count_at(tmp, panels, title, y_label))
}

fn by_agent_count_at(
    path: &Path,
    panels: &[(String, Vec<AgentSeries>)],
    title: &str,
    y_label: &str,
) -> Result<()> {
    register_font();
    let all = panels.iter().flat_map(|(_, s)| s.iter()).flat_map(|s| s.points.iter().map(|p| p.1));
    let (mut y_min, mut y_max) = (f64::INFINITY, f64::NEG_INFINITY);
    for y in all {
        y_min = y_min.min(y);
        y_max = y_max.max(y);
    }
    if !y_min.is_finite() {
        (y_min, y_max) = (0.0, 1.0);
    }
    let pad = ((y_max - y_min) * 0.08).max(1e-3);
    // One legend for all panels, in a strip of its own: inside a panel it
    // would hide the 9-agent points, which is where the lines end.
    let legend_width = 170;
    let width = 420 * panels.len().max(1) as u32 + legend_width;
    let root = BitMapBackend::new(path, (width, 520)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let root = root.titled(title, ("sans-serif", 18)).map_err(err)?;
    let (plots_area, legend_area) = root.split_horizontally(width - legend_width);
    let areas = plots_area.split_evenly((1, panels.len().max(1)));
    for (area, (panel_title, series)) in areas.iter().zip(panels) {
        let mut chart = ChartBuilder::on(area)
            .caption(panel_title, ("sans-serif", 16))
            .margin(12)
            .x_label_area_size(35)
            .y_label_area_size(60)
            .build_cartesian_2d(2f64..10f64, (y_min - pad)..(y_max + pad))
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("agents")
            .y_desc(y_label)
            .x_labels(9)
            // Only the team sizes the grid has: 3, 6 and 9.
            .x_label_formatter(&|x| {
                let n = x.round();
                if (x - n).abs() < 1e-6 && n % 3.0 == 0.0 { format!("{n:.0}") } else { String::new() }
            })
            .y_label_formatter(&|y| tick(*y, y_max - y_min))
            .draw()
            .map_err(err)?;
        for s in series {
            let c = color(s.color);
            chart
                .draw_series(LineSeries::new(s.points.clone(), c.stroke_width(if s.paper { 1 } else { 2 })))
                .map_err(err)?;
            let style = if s.paper { c.stroke_width(1) } else { c.filled() };
            chart.draw_series(s.points.iter().map(|&p| Circle::new(p, 4, style))).map_err(err)?;
        }
    }
    // Each algorithm once (the first panel that has it gives its colour),
    // then the two marker styles.
    let mut names: Vec<(&str, usize)> = Vec::new();
    for s in panels.iter().flat_map(|(_, series)| series).filter(|s| !s.paper) {
        if !names.iter().any(|(name, _)| *name == s.name) {
            names.push((&s.name, s.color));
        }
    }
    let font = ("sans-serif", 13).into_font();
    let (x, mut y) = (12, 60);
    for (name, i) in &names {
        let c = color(*i);
        legend_area.draw(&PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(2))).map_err(err)?;
        legend_area.draw(&Circle::new((x + 12, y), 4, c.filled())).map_err(err)?;
        legend_area.draw(&Text::new(name.to_string(), (x + 32, y - 7), font.clone())).map_err(err)?;
        y += 22;
    }
    y += 12;
    for (text, filled) in [("ours", true), ("the paper's", false)] {
        let style = if filled { BLACK.filled() } else { BLACK.stroke_width(1) };
        legend_area.draw(&Circle::new((x + 12, y), 4, style)).map_err(err)?;
        legend_area.draw(&Text::new(text, (x + 32, y - 7), font.clone())).map_err(err)?;
        y += 22;
    }
    root.present().map_err(err)?;
    Ok(())
}

/// Side-by-side bar panels, one per measure, one bar per model (Fig. 13).
pub fn bars(path: &Path, models: &[String], panels: &[(String, Vec<f64>)], title: &str) -> Result<()> {
    write_atomic_with(path, |tmp| bars_at(tmp, models, panels, title, None))
}

/// [`bars`] with `x_desc` under every panel's labels, for labels that do
/// not say what they are (`1×3`: a map and a team size).
pub fn bars_described(
    path: &Path,
    labels: &[String],
    panels: &[(String, Vec<f64>)],
    title: &str,
    x_desc: &str,
) -> Result<()> {
    write_atomic_with(path, |tmp| bars_at(tmp, labels, panels, title, Some(x_desc)))
}

fn bars_at(
    path: &Path,
    models: &[String],
    panels: &[(String, Vec<f64>)],
    title: &str,
    x_desc: Option<&str>,
) -> Result<()> {
    register_font();
    let width = 300 * panels.len().max(1) as u32;
    let root = BitMapBackend::new(path, (width, 420)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let (top, rest) = root.split_vertically(40);
    top.titled(title, ("sans-serif", 20)).map_err(err)?;
    let areas = rest.split_evenly((1, panels.len().max(1)));
    for (area, (measure, values)) in areas.iter().zip(panels) {
        let max = values.iter().copied().fold(0.0, f64::max).max(1e-12) * 1.15;
        let mut chart = ChartBuilder::on(area)
            .caption(measure, ("sans-serif", 15))
            .margin(12)
            .x_label_area_size(if x_desc.is_some() { 48 } else { 30 })
            .y_label_area_size(60)
            .build_cartesian_2d(0f64..models.len() as f64, 0f64..max)
            .map_err(err)?;
        let names = models.to_vec();
        let x_label = move |x: &f64| slot_label(&names, *x);
        let y_label = |y: &f64| tick(*y, max);
        let mut mesh = chart.configure_mesh();
        mesh.disable_x_mesh()
            .x_labels(models.len() * 2 + 1)
            .x_label_formatter(&x_label)
            .y_label_formatter(&y_label);
        if let Some(desc) = x_desc {
            mesh.x_desc(desc);
        }
        mesh.draw().map_err(err)?;
        chart
            .draw_series(values.iter().enumerate().map(|(i, &v)| {
                Rectangle::new([(i as f64 + 0.2, 0.0), (i as f64 + 0.8, v)], color(i).filled())
            }))
            .map_err(err)?;
    }
    root.present().map_err(err)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bundled_font_is_valid_and_pictures_are_written() {
        assert!(plotters::style::register_font("check", FontStyle::Normal, FONT).is_ok());
        let grid = Grid::parse("....\n.#..\n....\n", "t").unwrap();
        let dir = tempfile::tempdir().unwrap();
        let traj = dir.path().join("t.png");
        trajectories(&traj, &grid, &[vec![(0, 0), (0, 1), (0, 2)], vec![(2, 3), (2, 2)]], "paths").unwrap();
        let ent = dir.path().join("e.png");
        entropy_map(&ent, &grid, ndarray::Array2::from_elem((3, 4), 0.1).view(), 0.35, "entropy").unwrap();
        let cur = dir.path().join("c.png");
        curves(&cur, &[("a".into(), vec![(0.0, 1.0), (10.0, 2.0)])], "curves", "steps", "return").unwrap();
        let bar = dir.path().join("b.png");
        bars(&bar, &["qmix".into(), "kan-mix".into()], &[("params".into(), vec![1.0, 2.0])], "cost").unwrap();
        for p in [traj, ent, cur, bar] {
            let bytes = std::fs::read(&p).unwrap();
            assert_eq!(&bytes[1..4], b"PNG", "{}", p.display());
        }
    }
}
