"""The house picture: a top-down plan (rooms, walls, doors, windows, labelled objects), drawn on
pipeline/pictures/projection.py's canvas. The files the layout stage writes of a house (this
plan and its GLB) are pipeline/pictures/house_files.py."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from pipeline.geometry import object_footprint, room_polygon
from pipeline.pictures.projection import (
    MARGIN_PX,
    TITLE_LINE_PX,
    PlanCanvas,
    plan_canvas,
    title_lines,
)
from schemas.house import House, HouseObject, Wall

WALL_RGB = (40, 40, 40)
DOOR_RGB = (150, 90, 40)
WINDOW_RGB = (90, 170, 230)
BACKGROUND = (255, 255, 255)


def _font(size: int) -> ImageFont.FreeTypeFont:
    return ImageFont.load_default(size=size)


def _rgb255(rgb: tuple[float, float, float], lighten: float = 0.0) -> tuple[int, int, int]:
    return tuple(int(round(255 * (c + (1 - c) * lighten))) for c in rgb)  # type: ignore[return-value]


@dataclass
class _Labels:
    """Placed label boxes, so labels do not cover each other; the ones that would get a number
    and a legend line instead."""

    boxes: list[tuple[float, float, float, float]] = field(default_factory=list)
    legend: list[str] = field(default_factory=list)
    numbers: dict[str, int] = field(default_factory=dict)
    texts: list[str] = field(default_factory=list)  # the text of each box, in order

    def free(self, box: tuple[float, float, float, float]) -> bool:
        x0, y0, x1, y1 = box
        return all(x1 <= a or x0 >= c or y1 <= b or y0 >= d for a, b, c, d in self.boxes)


def draw_top_down(house: House, placed: _Labels | None = None) -> np.ndarray:
    """An RGB image (H x W x 3, uint8) of the house seen from above. Labels are drawn last,
    over the walls, each in a box no other label overlaps and inside the picture; room names
    are placed first, then objects' names, larger objects first, else a legend number.
    `placed` (optional) receives every label's box and text."""
    canvas = plan_canvas(house)
    title = title_lines(house)
    title_font = _font(16)
    width = canvas.width

    labels = placed if placed is not None else _Labels()
    layer = Image.new("RGB", (width, canvas.map_bottom + MARGIN_PX), BACKGROUND)
    draw = ImageDraw.Draw(layer)
    _draw_rooms(draw, house, canvas)
    objects = _draw_objects(draw, house, canvas)
    _draw_walls(draw, house, canvas)
    _draw_room_names(draw, house, canvas, labels)
    font = _font(12)
    for obj in objects:
        _label(draw, obj, canvas, labels, font)
    legend_h = _legend_height(labels.legend, width)
    image = Image.new("RGB", (width, layer.height + legend_h), BACKGROUND)
    image.paste(layer, (0, 0))
    draw = ImageDraw.Draw(image)
    for i, line in enumerate(title):
        draw.text((MARGIN_PX, MARGIN_PX + TITLE_LINE_PX * i), line, fill=(0, 0, 0), font=title_font)
    _draw_legend(draw, labels.legend, layer.height, width)
    return np.asarray(image)


def _draw_rooms(draw: ImageDraw.ImageDraw, house: House, canvas: PlanCanvas) -> None:
    for room in house.rooms:
        pts = [canvas.px(p.x, p.z) for p in room.floor_polygon]
        draw.polygon(pts, fill=_rgb255(room.floor_rgb, lighten=0.55), outline=(150, 150, 150))


def _draw_room_names(draw: ImageDraw.ImageDraw, house: House, canvas: PlanCanvas,
                     labels: _Labels) -> None:
    font = _font(20)
    for room in house.rooms:
        poly = room_polygon(room)
        centre = poly.representative_point()
        x, y = canvas.px(centre.x, centre.y)  # shapely y is our z
        text = f"{room.room_type} ({room.id})"
        xy, box = _inside(draw, (x, y), text, font, 3, canvas)
        labels.boxes.append(box)
        labels.texts.append(text)
        _outlined_text(draw, xy, text, font, (20, 20, 120), 3)


def _inside(draw: ImageDraw.ImageDraw, xy: tuple[float, float], text: str, font,
            outline: int, canvas: PlanCanvas) -> tuple[tuple[float, float],
                                                       tuple[float, float, float, float]]:
    """The centre nearest `xy` that keeps the outlined text inside the map area, and its box."""
    x0, y0, x1, y1 = draw.textbbox(xy, text, font=font, anchor="mm", stroke_width=outline)
    dx = max(0.0, MARGIN_PX / 2 - x0) - max(0.0, x1 - (canvas.width - MARGIN_PX / 2))
    dy = max(0.0, canvas.top - MARGIN_PX / 3 - y0) - max(0.0, y1 - (canvas.map_bottom
                                                                    + MARGIN_PX / 2))
    return (xy[0] + dx, xy[1] + dy), (x0 + dx, y0 + dy, x1 + dx, y1 + dy)


def _draw_walls(draw: ImageDraw.ImageDraw, house: House, canvas: PlanCanvas) -> None:
    width = max(3, int(round(house.walls[0].thickness_m * canvas.scale))) if house.walls else 3
    for wall in house.walls:
        draw.line(
            [canvas.px(wall.start.x, wall.start.z), canvas.px(wall.end.x, wall.end.z)],
            fill=WALL_RGB,
            width=width,
        )
    for wall in house.walls:
        for hole in wall.openings:
            a, b = _along(wall, hole.offset_m), _along(wall, hole.offset_m + hole.width_m)
            line = [canvas.px(*a), canvas.px(*b)]
            if hole.kind == "window":
                draw.line(line, fill=WINDOW_RGB, width=width + 2)
                draw.line(line, fill=(255, 255, 255), width=max(1, width // 3))
            else:
                draw.line(line, fill=(255, 255, 255), width=width + 2)
    for door in house.doors:
        _draw_door(draw, house, door.wall0, door.hole_polygon[0].x, door.width_m, canvas)


def _along(wall: Wall, offset: float) -> tuple[float, float]:
    d = np.array([wall.end.x - wall.start.x, wall.end.z - wall.start.z])
    d = d / np.linalg.norm(d)
    return (wall.start.x + d[0] * offset, wall.start.z + d[1] * offset)


def _draw_door(
    draw: ImageDraw.ImageDraw,
    house: House,
    wall_id: str,
    offset: float,
    width: float,
    canvas: PlanCanvas,
) -> None:
    """The door leaf (or leaves) swung open into wall0's room, with its swing arc."""
    wall = next(w for w in house.walls if w.id == wall_id)
    d = np.array([wall.end.x - wall.start.x, wall.end.z - wall.start.z])
    d = d / np.linalg.norm(d)
    n = np.array([-d[1], d[0]])
    leaves = (
        [(offset, 1.0, width)]
        if width < 2.0
        else [(offset, 1.0, width / 2), (offset + width, -1.0, width / 2)]
    )
    for hinge_off, sign, leaf in leaves:
        hinge = np.array(_along(wall, hinge_off))
        tip = hinge + n * leaf
        draw.line([canvas.px(*hinge), canvas.px(*tip)], fill=DOOR_RGB, width=3)
        arc = [
            hinge + leaf * (np.cos(t) * d * sign + np.sin(t) * n)
            for t in np.linspace(0, np.pi / 2, 12)
        ]
        draw.line([canvas.px(*p) for p in arc], fill=DOOR_RGB, width=1)


def _object_order(obj: HouseObject) -> int:
    return {"floor": 0, "wall": 1}.get(obj.support, 2)


def _draw_objects(draw: ImageDraw.ImageDraw, house: House, canvas: PlanCanvas
                  ) -> list[HouseObject]:
    """Every object's footprint and front; returns them in labelling order (larger first)."""
    objects = sorted(house.objects, key=lambda o: (_object_order(o), o.id))
    for obj in objects:
        pts = [canvas.px(x, z) for x, z in object_footprint(obj).exterior.coords[:-1]]
        outline = (0, 0, 0) if obj.support == "floor" else (90, 90, 90)
        draw.polygon(pts, fill=_rgb255(obj.rgb, lighten=0.15), outline=outline)
        _front_tick(draw, obj, canvas)
    # bigger objects get their labels first
    return sorted(objects, key=lambda o: (_object_order(o), -o.size.x * o.size.z, o.id))


def _front_tick(draw: ImageDraw.ImageDraw, obj: HouseObject, canvas: PlanCanvas) -> None:
    """A short line from the centre toward the object's front."""
    a = np.radians(obj.yaw_deg)
    front = np.array([np.sin(a), np.cos(a)])
    c = np.array([obj.position.x, obj.position.z])
    tip = c + front * obj.size.z / 2
    draw.line([canvas.px(*c), canvas.px(*tip)], fill=(60, 60, 60), width=1)


def _label(
    draw: ImageDraw.ImageDraw,
    obj: HouseObject,
    canvas: PlanCanvas,
    labels: _Labels,
    font: ImageFont.FreeTypeFont,
) -> None:
    """The name on the object if it fits among the labels so far, else a legend number; an
    object with neither is left unlabelled (its shape is still drawn)."""
    x, y = canvas.px(obj.position.x, obj.position.z)
    number = labels.numbers.get(obj.name, len(labels.numbers) + 1)
    half_h = obj.size.z * canvas.scale / 2  # try the middle, then the top and bottom edges
    spots = [(x, y), (x, y - half_h), (x, y + half_h)]
    for text, (sx, sy) in ((t, spot) for t in (obj.name, str(number)) for spot in spots):
        xy, box = _inside(draw, (sx, sy), text, font, 2, canvas)  # inside the picture
        if not labels.free(box):
            continue
        labels.boxes.append(box)
        labels.texts.append(text)
        _outlined_text(draw, xy, text, font, (0, 0, 0), 2)
        if text != obj.name and obj.name not in labels.numbers:
            labels.numbers[obj.name] = number
            labels.legend.append(f"{number}: {obj.name}")
        return


LEGEND_LINE_PX = 16
LEGEND_MIN_COL_PX = 280


def _legend_columns(legend: list[str], width: int) -> tuple[int, int, int]:
    """(columns, rows, column width): columns as wide as the longest line, so none is cut;
    a line wider than the picture wraps (`_legend_lines`)."""
    font = _font(12)
    room = width - 2 * MARGIN_PX
    col_px = min(room, max([LEGEND_MIN_COL_PX, *(int(font.getlength(t)) + 16 for t in legend)]))
    cols = max(1, room // col_px)
    lines = _legend_lines(legend, col_px - 16)
    return cols, -(-len(lines) // cols), col_px


def _legend_lines(legend: list[str], px: int) -> list[str]:
    font = _font(12)
    out = []
    for line in legend:
        words, current = line.split(), ""
        for word in words:
            trial = f"{current} {word}".strip()
            if current and font.getlength(trial) > px:
                out.append(current)
                current = "   " + word
            else:
                current = trial
        out.append(current)
    return out


def _legend_height(legend: list[str], width: int) -> int:
    if not legend:
        return 0
    _, rows, _ = _legend_columns(legend, width)
    return 30 + rows * LEGEND_LINE_PX + MARGIN_PX


def _draw_legend(draw: ImageDraw.ImageDraw, legend: list[str], top: int, width: int) -> None:
    if not legend:
        return
    font = _font(12)
    cols, rows, col_px = _legend_columns(legend, width)
    draw.text((MARGIN_PX, top), "objects labelled by number:", fill=(0, 0, 0), font=_font(14))
    for i, line in enumerate(_legend_lines(legend, col_px - 16)):
        col, row = divmod(i, rows)
        xy = (MARGIN_PX + col * col_px, top + 24 + row * LEGEND_LINE_PX)
        draw.text(xy, line, fill=(0, 0, 0), font=font)


def _outlined_text(draw, xy: tuple[float, float], text: str, font, fill: tuple[int, int, int],
                   outline: int) -> None:
    """A label centred on xy, outlined in white so it reads over any floor or object."""
    draw.text(xy, text, fill=fill, font=font, anchor="mm", stroke_width=outline,
              stroke_fill=(255, 255, 255))
