"""`divscene download`: fetch a published dataset by its manifest, in parallel, resumably, verified.

SOURCE is a dataset root: a local directory, an http(s):// URL (fetched with httpx, resumed with
Range requests) or any other fsspec URL (resumed by seeking). The manifest is fetched first and
every path in it is checked before anything is written. Each file is written to
`DEST/.partial/<path>`, synced and renamed into place only once its size and sha256 match the
manifest, so no file ever sits under its final name half-written. A partial file left by an
interrupted run is resumed; a file that fails verification is fetched once more from scratch,
then the download fails naming it.

One run at a time per DEST (a lock file, `DEST/.download.lock`; a second run fails with one
line). The bytes are verified by reading the file back, not from what the transfer saw, before
the rename. Nothing is written through a symlink inside DEST (a `DEST/.partial` or a directory
of the dataset that is a symlink stops the run), and a body that is an HTML page where the
manifest names another file (a login or error page) is named as such and deleted, not kept as
a partial to resume. A download of some configs only rewrites the card's front matter to the
configs and splits it fetched, so `datasets.load_dataset(DEST, config)` loads them, and the
manifest written to DEST lists exactly what is there.
"""
