# The Qt application.
