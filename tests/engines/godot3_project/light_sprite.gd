# Loads cell 0 of a baked sheet (albedo + normal map, its rect and pivot from the manifest)
# on a Sprite lit only by one Light2D (CanvasItemMaterial light-only), puts the light far to
# the left, right, above and below, and saves the viewport read back for each as
# $S25D_OUT/lit_<side>.png, then quits. Run: godot3 --path . -s light_sprite.gd
extends SceneTree

const SIDES = [["left", Vector2(-1, 0)], ["right", Vector2(1, 0)], ["above", Vector2(0, -1)], ["below", Vector2(0, 1)]]
const LIGHT_DISTANCE = 2000.0
const LIGHT_HEIGHT = 700.0
const SETTLE_FRAMES = 4

var viewport: Viewport
var light: Light2D
var centre: Vector2
var out_dir: String
var side := 0
var wait := 0


func load_texture(path: String) -> ImageTexture:
	var image := Image.new()
	var error := image.load(path)
	if error != OK:
		printerr("s25d light test: cannot load ", path, ": error ", error)
		quit(2)
	var texture := ImageTexture.new()
	texture.create_from_image(image, 0)
	return texture


func white_texture() -> ImageTexture:
	var image := Image.new()
	image.create(16, 16, false, Image.FORMAT_RGBA8)
	image.fill(Color(1, 1, 1, 1))
	var texture := ImageTexture.new()
	texture.create_from_image(image, 0)
	return texture


func _init() -> void:
	var manifest_path := OS.get_environment("S25D_MANIFEST")
	out_dir = OS.get_environment("S25D_OUT")
	var file := File.new()
	if file.open(manifest_path, File.READ) != OK:
		printerr("s25d light test: cannot read ", manifest_path)
		quit(2)
		return
	var manifest = JSON.parse(file.get_as_text()).result
	file.close()
	var folder := manifest_path.get_base_dir()
	var cell = manifest["frames"][0]
	var size := Vector2(cell["w"], cell["h"])

	viewport = Viewport.new()
	viewport.size = size
	viewport.transparent_bg = true
	viewport.usage = Viewport.USAGE_2D
	viewport.render_target_update_mode = Viewport.UPDATE_ALWAYS
	get_root().add_child(viewport)

	var sprite := Sprite.new()
	sprite.texture = load_texture(folder.plus_file(manifest["sheets"]["albedo"]))
	sprite.normal_map = load_texture(folder.plus_file(manifest["sheets"]["normal"]))
	sprite.region_enabled = true
	sprite.region_rect = Rect2(cell["x"], cell["y"], cell["w"], cell["h"])
	sprite.centered = false
	var pivot := Vector2(manifest["pivot"]["x"], manifest["pivot"]["y"])
	sprite.offset = -pivot
	sprite.position = pivot
	var material := CanvasItemMaterial.new()
	material.light_mode = CanvasItemMaterial.LIGHT_MODE_LIGHT_ONLY
	sprite.material = material
	viewport.add_child(sprite)
	centre = size / 2

	light = Light2D.new()
	light.texture = white_texture()
	light.texture_scale = 2.0 * (LIGHT_DISTANCE + size.length()) / 16.0
	light.range_height = LIGHT_HEIGHT
	light.energy = 1.0
	viewport.add_child(light)
	place_light()


func place_light() -> void:
	light.position = centre + SIDES[side][1] * LIGHT_DISTANCE
	wait = SETTLE_FRAMES


func _idle(_delta: float) -> bool:
	if side >= SIDES.size():
		return true
	if wait > 0:
		wait -= 1
		return false
	var image := viewport.get_texture().get_data()
	image.flip_y()
	image.save_png(out_dir.plus_file("lit_%s.png" % SIDES[side][0]))
	side += 1
	if side >= SIDES.size():
		quit()
		return true
	place_light()
	return false
