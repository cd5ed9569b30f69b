# VTK+Qt widgets: slice views, the 3D view and overlays. They know nothing of the optimizer.
