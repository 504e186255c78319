"""Physical and planet constants, each with its source.  SI units throughout."""

#: Standard acceleration of gravity [m/s^2] (CGPM 1901; also Isp's definition).
G0_STANDARD = 9.80665

#: Earth radius [m] used by the thesis (Chang 2020, ``main.m``: ``Re = 6378100``).
EARTH_RADIUS_THESIS = 6_378_100.0

#: Specific gas constant of dry air [J/(kg K)] (issue 2; US 1976: R*/M0 = 287.053).
R_AIR = 287.05

#: Thesis SATP launch site (Chang 2020, Table 4): altitude [m], temperature [K], density [kg/m^3].
SATP_ALTITUDE = 0.0
SATP_TEMPERATURE = 298.15
SATP_DENSITY = 1.225

#: Temperature of the thesis's first isothermal layer, 11-25 km [K] (thesis Sec. 3.3.1).
TROPOPAUSE_TEMPERATURE = 216.66
