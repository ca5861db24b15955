"""The gallery site: static HTML pages of compiled scenes, their partitions, planner files,
solver results and one execution played back (`s3o gallery`, `make gallery`).

`runs` solves each kept partition and grounds and executes the scene once (or reads the
cached record); `scene_page` turns a compiled folder into one page's markup and data;
`site` writes `index.html` and one `<scene>.html` per folder, self-contained (images as data
URIs, the stylesheet and script inlined from `template/`), byte-identical for the same inputs.
"""
