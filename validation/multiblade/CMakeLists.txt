# Suite 6: twelve blades on a casing high spot; free response between knocks (fft.csv)
# against the modal frequencies. validation_multiblade: the gaps after the first two
# knocks; validation_multiblade_long: all twelve of one revolution (label long).
rub_add_suite(validation_multiblade SOURCES test_multiblade.cpp TIMEOUT 300)
rub_add_suite(validation_multiblade_long SOURCES test_multiblade.cpp LABELS long TIMEOUT 1800)
target_compile_definitions(validation_multiblade_long PRIVATE RUB_LONG=1)
