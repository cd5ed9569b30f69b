# CPack: DEB and TGZ packages of the app and the CLI.
