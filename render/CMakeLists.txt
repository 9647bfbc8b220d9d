# Off-screen renderer (issue: OSMesa renderer). Empty until that work lands; the
# option STARLING_BUILD_RENDER already selects it.
