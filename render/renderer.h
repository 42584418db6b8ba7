// render: placeholder header replaced by the renderer work.
#pragma once
