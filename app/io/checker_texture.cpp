#include "app/io/checker_texture.h"

#include <string>

#include "core/error.h"

namespace bfree {

RgbImage checker_texture(int size, int checkers) {
    if (size < 1 || checkers < 1 || checkers > size)
        throw InvalidInputError("checker_texture: need 1 <= checkers <= size, got " + std::to_string(checkers) +
                                " checkers on " + std::to_string(size) + " pixels");
    RgbImage image(size, size, kCheckerLight);
    for (int y = 0; y < size; ++y) {
        const int row = int(long(y) * checkers / size);
        for (int x = 0; x < size; ++x)
            if ((row + int(long(x) * checkers / size)) % 2 == 1) image.set(x, y, kCheckerDark);
    }
    return image;
}

}  // namespace bfree
