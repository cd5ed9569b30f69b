# The demo case and desktop integration files.
