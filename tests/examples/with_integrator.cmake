# cmake -DMODEL=FILE -DINTEGRATOR=NAME -DOUT=FILE -P with_integrator.cmake
# Writes MODEL with its analysis.integrator replaced by INTEGRATOR (every example names one).
file(READ ${MODEL} text)
string(REGEX REPLACE "integrator: [a-z0-9]+" "integrator: ${INTEGRATOR}" text "${text}")
file(WRITE ${OUT} "${text}")
